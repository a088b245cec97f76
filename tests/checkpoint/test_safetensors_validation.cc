// safetensors: good files read exactly; every check of the reference implementation, plus
// duplicate keys, refuses a bad file with a message naming the problem.
#include <catch2/catch.hpp>

#include "tests/checkpoint/test_support.h"
#include "tools/common/file_bytes.h"
#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/safetensors_file.h"

namespace flipnet::tools {
namespace {

using Catch::Contains;

TensorMap read_fixture(const std::string& name) {
  return read_safetensors(read_file_bytes(testing::fixture(name), kCheckpointFile), name);
}

TEST_CASE("safetensors: every dtype, rank-0, empty, metadata, keys out of offset order") {
  const TensorMap tensors = read_fixture("good.safetensors");
  testing::check_matches_expected("good.safetensors", tensors);
  CHECK(tensors.at("i64_scalar").shape.empty());
  CHECK(tensors.at("empty").values.empty());
  CHECK(tensors.at("c64").shape == std::vector<int64_t>{1, 2});
  testing::check_matches_expected("small_ok.safetensors", read_fixture("small_ok.safetensors"));
}

TEST_CASE("safetensors: offsets must tile the buffer") {
  CHECK_THROWS_WITH(read_fixture("overlapping_offsets.safetensors"),
                    Contains("tensor 'b' data_offsets [4, 8] overlap the previous tensor"));
  CHECK_THROWS_WITH(read_fixture("gap_in_offsets.safetensors"),
                    Contains("tensor 'b' data_offsets [12, 16] leave a gap"));
  CHECK_THROWS_WITH(read_fixture("trailing_bytes.safetensors"),
                    Contains("cover 12 bytes of a 16-byte data buffer (trailing bytes)"));
  CHECK_THROWS_WITH(read_fixture("truncated_buffer.safetensors"),
                    Contains("cover 12 bytes of a 10-byte data buffer (file is truncated)"));
  CHECK_THROWS_WITH(
      read_fixture("size_mismatch.safetensors"),
      Contains("tensor 'a': data_offsets [0, 8] span 8 bytes, but F32 (3,) needs 12"));
}

TEST_CASE("safetensors: header checks") {
  CHECK_THROWS_WITH(read_fixture("duplicate_key.safetensors"),
                    Contains("header has the key 'a' twice"));
  CHECK_THROWS_WITH(read_fixture("dtype_f8.safetensors"),
                    Contains("dtype 'F8_E4M3' is a sub-16-bit float, which is not supported"));
  CHECK_THROWS_WITH(read_fixture("dtype_unknown.safetensors"),
                    Contains("dtype 'Q4' is not a safetensors dtype"));
  CHECK_THROWS_WITH(read_fixture("metadata_not_string.safetensors"),
                    Contains("__metadata__ value 'epochs' is not a string"));
  CHECK_THROWS_WITH(read_fixture("header_not_json.safetensors"),
                    Contains("header is not valid JSON"));
  CHECK_THROWS_WITH(read_fixture("header_past_end.safetensors"),
                    Contains("header length 4096 runs past the 15-byte file"));
  CHECK_THROWS_WITH(read_fixture("header_too_large.safetensors"),
                    Contains("header length 200000000 exceeds the safetensors limit"));
}

std::vector<uint8_t> with_header(const std::string& header, size_t data_bytes = 0) {
  std::vector<uint8_t> bytes(8, 0);
  uint64_t n = header.size();
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<uint8_t>(n >> (8 * i));
  bytes.insert(bytes.end(), header.begin(), header.end());
  bytes.resize(bytes.size() + data_bytes, 0);
  return bytes;
}

TEST_CASE("safetensors: structural checks on hand-made headers") {
  CHECK_THROWS_WITH(read_safetensors({1, 2, 3}, "s.st"), Contains("s.st: 3 bytes, too short"));
  CHECK_THROWS_WITH(read_safetensors(with_header(" {}"), "s.st"),
                    Contains("header does not start with '{'"));
  CHECK_THROWS_WITH(read_safetensors(with_header("{\"a\":[]}"), "s.st"),
                    Contains("tensor 'a': header entry is not an object"));
  CHECK_THROWS_WITH(
      read_safetensors(with_header(R"({"a":{"dtype":"F32","shape":[-1],"data_offsets":[0,0]}})"),
                       "s.st"),
      Contains("'shape' holds something other than a non-negative integer"));
  CHECK_THROWS_WITH(
      read_safetensors(with_header(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[4,0]}})"),
                       "s.st"),
      Contains("data_offsets END is before BEGIN"));
  CHECK_THROWS_WITH(
      read_safetensors(
          with_header(
              R"({"a":{"dtype":"F32","shape":[4294967296,4294967296],"data_offsets":[0,0]}})"),
          "s.st"),
      Contains("has more than 67108864 elements"));
  CHECK_THROWS_WITH(
      read_safetensors(with_header(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[4,8]}})", 8),
                       "s.st"),
      Contains("leave a gap after the previous tensor, which ends at 0"));
  CHECK_THROWS_WITH(read_safetensors(with_header(R"({"x":{"a":1,"a":2}})"), "s.st"),
                    Contains("header has the key 'a' twice"));
  CHECK_THROWS_WITH(read_safetensors(with_header("{\"\xff\":1}"), "s.st"),
                    Contains("header is not valid JSON"));
  // No tensors and no buffer is a valid (empty) file; so are zero-size dims beside huge ones.
  CHECK(read_safetensors(with_header("{}"), "s.st").empty());
  CHECK(
      read_safetensors(
          with_header(R"({"e":{"dtype":"F64","shape":[0,1000000],"data_offsets":[0,0]}})"), "s.st")
          .at("e")
          .numel() == 0);
}

}  // namespace
}  // namespace flipnet::tools

// Files the torch reader must refuse, each with a message that names the problem and, where
// there is one, the fix.
#include <catch2/catch.hpp>

#include "tests/checkpoint/test_support.h"
#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/checkpoint_reader.h"

namespace flipnet::tools {
namespace {

using Catch::Contains;
using namespace std::string_literals;

CheckpointSource read_fixture(const std::string& name) {
  return read_checkpoint(testing::fixture(name));
}

TEST_CASE("refused: legacy pre-1.6 torch.save format") {
  CHECK_THROWS_WITH(read_fixture("legacy_format.pt"),
                    Contains("legacy torch.save format") && Contains("re-save with torch>=1.6"));
}

TEST_CASE("refused: TorchScript archive") {
  CHECK_THROWS_WITH(read_fixture("torchscript.pt"),
                    Contains("TorchScript") && Contains("state_dict()"));
}

TEST_CASE("refused: a whole module holding what is not a module, tensor or plain value") {
  testing::ScratchDir dir;
  // torch.save(model) where model.stats is a numpy array: refused by name, never imported.
  const std::string pickle =
      "\x80\x02"
      "c__main__\nNet\n)\x81}X\x05\x00\x00\x00stats"
      "cnumpy\nzeros\n)Rsb."s;
  testing::write_bytes(
      dir.path("numpy_attr.pt"),
      testing::make_stored_zip({{"archive/data.pkl", {pickle.begin(), pickle.end()}}}));
  CHECK_THROWS_WITH(read_checkpoint(dir.path("numpy_attr.pt")),
                    Contains("offset 0x1d: pickle GLOBAL 'numpy zeros' is not allowed") &&
                        Contains("numpy arrays are not supported"));
}

TEST_CASE("refused: top level is not a dict") {
  CHECK_THROWS_WITH(read_fixture("top_level_list.pt"),
                    Contains("data.pkl top level has type list, expected a state dict") &&
                        Contains("a whole module"));
}

TEST_CASE("refused: compressed zip records") {
  CHECK_THROWS_WITH(read_fixture("compressed_records.pt"),
                    Contains("' is compressed (zip method 8)") && Contains("STORED"));
}

TEST_CASE("refused: byteorder 'big' and unknown .format_version") {
  CHECK_THROWS_WITH(read_fixture("byteorder_big.pt"),
                    Contains("'byteorder' says 'big'") && Contains("big-endian"));
  CHECK_THROWS_WITH(read_fixture("format_version_9.pt"), Contains("'.format_version' is '9'"));
}

TEST_CASE("refused: views outside their storage and negative strides") {
  CHECK_THROWS_WITH(read_fixture("view_out_of_bounds.pt"),
                    Contains("tensor 'w'") && Contains("reaches element 6 of storage '0'") &&
                        Contains("holds 6 elements"));
  CHECK_THROWS_WITH(read_fixture("negative_stride.pt"),
                    Contains("tensor 'w'") && Contains("negative stride (-1,)"));
}

TEST_CASE("refused: storage record size differs from numel x element size") {
  CHECK_THROWS_WITH(read_fixture("record_size_mismatch.pt"),
                    Contains("'record_size_mismatch/data/0' has 24 bytes") &&
                        Contains("FloatStorage of 8 elements"));
}

TEST_CASE("refused: a record whose CRC does not match") {
  CHECK_THROWS_WITH(read_fixture("crc_mismatch.pt"),
                    Contains("zip record 'crc_mismatch/data/5': CRC error"));
}

TEST_CASE("refused: missing storage record") {
  CHECK_THROWS_WITH(read_fixture("missing_record.pt"),
                    Contains("storage record 'missing_record/data/7' is missing"));
}

TEST_CASE("refused: non-empty tensor metadata and untyped storages") {
  CHECK_THROWS_WITH(read_fixture("metadata_not_empty.pt"),
                    Contains("tensor metadata (conjugate/negative bits) is not supported"));
  CHECK_THROWS_WITH(read_fixture("untyped_storage.pt"),
                    Contains("'torch UntypedStorage' is not allowed") && Contains("float32"));
}

TEST_CASE("refused: PYTORCH1, tar, plain pickles, unknown and empty files") {
  testing::ScratchDir dir;
  testing::write_text(dir.path("pytorch1.pt"), "PYTORCH1 and then something");
  CHECK_THROWS_WITH(read_checkpoint(dir.path("pytorch1.pt")), Contains("obsolete PyTorch"));

  std::vector<uint8_t> tar(1024, 0);
  std::memcpy(tar.data() + 257, "ustar", 5);
  testing::write_bytes(dir.path("old.tar"), tar);
  CHECK_THROWS_WITH(read_checkpoint(dir.path("old.tar")), Contains("PYTORCH1 / tar"));

  testing::write_bytes(dir.path("plain.pkl"), {0x80, 0x04, 0x95, 0, 0, 0, 0, 0, 0, 0, 0, '.'});
  CHECK_THROWS_WITH(read_checkpoint(dir.path("plain.pkl")), Contains("plain Python pickle"));

  testing::write_text(dir.path("notes.txt"), "hello world");
  CHECK_THROWS_WITH(read_checkpoint(dir.path("notes.txt")),
                    Contains("not a recognised checkpoint (first bytes 68 65 6c 6c 6f 20 77 6f)"));

  testing::write_text(dir.path("empty.pt"), "");
  CHECK_THROWS_WITH(read_checkpoint(dir.path("empty.pt")), Contains("empty.pt: file is empty"));
  CHECK_THROWS_WITH(read_checkpoint(dir.path("absent.pt")), Contains("absent.pt: no such file"));
}

TEST_CASE("refused: a zip whose first entry has no folder") {
  testing::ScratchDir dir;
  testing::write_bytes(dir.path("flat.pt"),
                       testing::make_stored_zip({{"data.pkl", {0x80, 0x02, 'N', '.'}}}));
  CHECK_THROWS_WITH(read_checkpoint(dir.path("flat.pt")),
                    Contains("first zip entry 'data.pkl' has no folder"));
}

TEST_CASE("refused: a zip without data.pkl") {
  testing::ScratchDir dir;
  testing::write_bytes(dir.path("nodata.pt"),
                       testing::make_stored_zip({{"archive/version", {'3', '\n'}}}));
  CHECK_THROWS_WITH(read_checkpoint(dir.path("nodata.pt")),
                    Contains("no record 'archive/data.pkl'"));
}

}  // namespace
}  // namespace flipnet::tools

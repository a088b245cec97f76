// Every value read from a torch.save zip equals what PyTorch saved (expected.json, written by
// make_fixtures.py from the same tensors), for every dtype, protocol and top-level dict kind.
#include <catch2/catch.hpp>

#include "tests/checkpoint/test_support.h"
#include "tools/common/file_bytes.h"
#include "tools/export/checkpoint/torch_checkpoint.h"

namespace flipnet::tools {
namespace {

TensorMap read_fixture(const std::string& name) {
  return read_torch_zip(read_file_bytes(testing::fixture(name), kCheckpointFile), name);
}

TEST_CASE("torch zip: every dtype widens exactly to double (plain dict top level)") {
  const TensorMap tensors = read_fixture("dtypes.pt");
  testing::check_matches_expected("dtypes.pt", tensors);
  CHECK(tensors.at("f16").source_dtype == "float16");
  CHECK(tensors.at("bf16").source_dtype == "bfloat16");
  CHECK(tensors.at("i64").values[0] == -1099511627776.0);
  CHECK(tensors.at("c64").shape == std::vector<int64_t>{2, 2});  // complex -> (..., re/im)
}

TEST_CASE("torch zip: BatchNorm state dict with int64 0-dim num_batches_tracked") {
  const TensorMap tensors = read_fixture("batchnorm.pt");
  testing::check_matches_expected("batchnorm.pt", tensors);
  const Tensor& tracked = tensors.at("num_batches_tracked");
  CHECK(tracked.shape.empty());
  CHECK(tracked.source_dtype == "int64");
  CHECK(tracked.values == std::vector<double>{3.0});
}

TEST_CASE("torch zip: dict(named_parameters()) unwraps _rebuild_parameter") {
  testing::check_matches_expected("parameters.pt", read_fixture("parameters.pt"));
}

TEST_CASE("torch zip: OrderedDict state dict with _metadata in pickle protocols 2, 4 and 5") {
  for (const char* name : {"mlp_state_dict.pt", "mlp_protocol4.pt", "mlp_protocol5.pt"}) {
    testing::check_matches_expected(name, read_fixture(name));
  }
}

TEST_CASE("torch zip: PyTorch 2.x records, numeric storage order, aligned data, views") {
  testing::check_matches_expected("pytorch2_records.pt", read_fixture("pytorch2_records.pt"));
}

TEST_CASE("torch zip: CRC 0 (not computed, torch>=2.6 compute_crc32=False) is accepted") {
  testing::check_matches_expected("crc_not_computed.pt", read_fixture("crc_not_computed.pt"));
}

TEST_CASE("torch zip: an empty 7th (metadata) argument of _rebuild_tensor_v2 is accepted") {
  testing::check_matches_expected("metadata_empty.pt", read_fixture("metadata_empty.pt"));
}

TEST_CASE("torch zip: GOPS-style apprfunc files keep every key") {
  const std::string name = "gops_run_multi/apprfunc/apprfunc_500.pkl";
  testing::check_matches_expected(name, read_fixture(name));
}

}  // namespace
}  // namespace flipnet::tools

// Views saved by torch.save share one storage; the reader copies each to dense row-major using
// its storage offset and strides: transposes, offset slices, stride-0 expand, 0-dim, empty.
#include <catch2/catch.hpp>

#include "tests/checkpoint/test_support.h"
#include "tools/common/file_bytes.h"
#include "tools/export/checkpoint/torch_checkpoint.h"

namespace flipnet::tools {
namespace {

TEST_CASE("torch zip views: values equal PyTorch's contiguous copies") {
  const TensorMap tensors =
      read_torch_zip(read_file_bytes(testing::fixture("views.pt"), kCheckpointFile), "views.pt");
  testing::check_matches_expected("views.pt", tensors);

  const Tensor& base = tensors.at("base");
  const Tensor& transposed = tensors.at("transposed");
  REQUIRE(base.shape == std::vector<int64_t>{4, 6});
  REQUIRE(transposed.shape == std::vector<int64_t>{6, 4});
  for (size_t i = 0; i < 4; ++i) {
    for (size_t j = 0; j < 6; ++j) CHECK(transposed.values[j * 4 + i] == base.values[i * 6 + j]);
  }
  const Tensor& offset = tensors.at("offset_view");  // base[1:3, 2:5]
  REQUIRE(offset.shape == std::vector<int64_t>{2, 3});
  CHECK(offset.values[0] == base.values[1 * 6 + 2]);
  CHECK(offset.values[5] == base.values[2 * 6 + 4]);
  CHECK(tensors.at("element").shape.empty());
  CHECK(tensors.at("element").values == std::vector<double>{base.values[1 * 6 + 3]});

  const Tensor& expand = tensors.at("expand");  // (3,1) expanded to (3,4): stride 0
  REQUIRE(expand.shape == std::vector<int64_t>{3, 4});
  for (size_t r = 0; r < 3; ++r) {
    for (size_t c = 1; c < 4; ++c) CHECK(expand.values[r * 4 + c] == expand.values[r * 4]);
  }
  CHECK(tensors.at("zero_dim").shape.empty());
  CHECK(tensors.at("zero_dim").values == std::vector<double>{2.5});
  CHECK(tensors.at("empty").shape == std::vector<int64_t>{0, 3});
  CHECK(tensors.at("empty").values.empty());
  CHECK(tensors.at("empty_f64").source_dtype == "float64");
}

}  // namespace
}  // namespace flipnet::tools

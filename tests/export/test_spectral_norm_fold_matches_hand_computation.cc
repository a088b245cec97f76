// weight = weight_orig / (u^T W v), as torch.nn.utils.spectral_norm computes it in eval.
#include <catch2/catch.hpp>

#include "tests/support/test_models.h"
#include "tools/common/tool_error.h"
#include "tools/export/model_detection.h"
#include "tools/export/spectral_norm.h"

namespace flipnet::tools {
namespace {

Tensor tensor(std::vector<int64_t> shape, std::vector<double> values) {
  Tensor t;
  t.shape = std::move(shape);
  t.values = std::move(values);
  t.source_dtype = "float32";
  return t;
}

TEST_CASE("sigma and the folded weight of a 2x3 layer, by hand") {
  const Tensor w = tensor({2, 3}, {1, 2, 3, 4, 5, 6});
  const Tensor u = tensor({2}, {0.6, 0.8});
  const Tensor v = tensor({3}, {1, 0, -1});
  // W v = (1 - 3, 4 - 6) = (-2, -2); u . (W v) = -1.2 - 1.6 = -2.8
  CHECK(spectral_norm_sigma(w, u, v, "x") == Approx(-2.8).epsilon(1e-15));
  const std::vector<double> folded = fold_spectral_norm(w, u, v, "x");
  const std::vector<double> expected{1 / -2.8, 2 / -2.8, 3 / -2.8, 4 / -2.8, 5 / -2.8, 6 / -2.8};
  REQUIRE(folded.size() == expected.size());
  for (size_t i = 0; i < folded.size(); ++i) CHECK(folded[i] == Approx(expected[i]).epsilon(1e-15));
}

TEST_CASE("a conv-shaped weight_orig is reshaped to (out, -1)") {
  const Tensor w = tensor({2, 1, 2}, {1, 2, 3, 4});
  const Tensor u = tensor({2}, {1, 0});
  const Tensor v = tensor({2}, {0, 1});
  CHECK(spectral_norm_sigma(w, u, v, "conv") == 2.0);
}

TEST_CASE("mismatched u/v and a zero sigma are refused, naming the tensor") {
  const Tensor w = tensor({2, 2}, {1, 0, 0, 1});
  CHECK_THROWS_WITH(
      spectral_norm_sigma(w, tensor({3}, {1, 1, 1}), tensor({2}, {1, 1}), "L.weight_orig"),
      Catch::Matchers::Contains("L.weight_orig"));
  CHECK_THROWS_WITH(
      spectral_norm_sigma(w, tensor({2}, {1, 0}), tensor({2}, {0, 1}), "L.weight_orig"),
      Catch::Matchers::Contains("sigma"));
}

TEST_CASE("the parametrizations form (original, 0._u, 0._v) folds the same way") {
  TensorMap m;
  m["0.parametrizations.weight.original"] = tensor({1, 2}, {3, 4});
  m["0.parametrizations.weight.0._u"] = tensor({1}, {1});
  m["0.parametrizations.weight.0._v"] = tensor({2}, {0.6, 0.8});  // sigma = 1.8 + 3.2 = 5
  m["0.bias"] = tensor({1}, {0.5});
  const ModelSpec s = build_model_spec(testing::source_of(m), {}, nullptr);
  CHECK(s.source_architecture == blob::SourceArchitecture::kSpectralNormMlp);
  REQUIRE(s.policy.size() == 1);
  CHECK(s.policy[0].weight[0] == Approx(0.6));
  CHECK(s.policy[0].weight[1] == Approx(0.8));
}

}  // namespace
}  // namespace flipnet::tools

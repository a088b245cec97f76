// The self-test vector: obs_len + 3 seeded observations within the observation scale,
// float32-exact, reproducible, with the reference policy's action after the last, and drawn
// smaller when full-range inputs would leave the action in a saturated tanh.
#include <catch2/catch.hpp>

#include <cmath>

#include "tests/support/test_models.h"
#include "tools/export/model_detection.h"
#include "tools/export/reference_policy.h"
#include "tools/export/self_test.h"

namespace flipnet::tools {
namespace {

ModelSpec flipnet_spec(double weight_scale) {
  testing::Rng rng(81);
  TensorMap map = testing::flipnet_tensors(5, 4, {8}, 2, true, testing::TestNorm::kNone, rng);
  for (auto& [key, t] : map) {
    if (key.find("weight") != std::string::npos)
      for (double& v : t.values) v *= weight_scale;
  }
  ExportOptions o;
  o.activation = blob::Activation::kRelu;
  o.obs_scale = std::vector<double>{0.5, 2, 1, 0.1};
  o.obs_shift = std::vector<double>{1, 0, -3, 0};
  return build_model_spec(testing::source_of(map), o, nullptr);
}

TEST_CASE("obs_len + 3 steps, network inputs in -1..1, float32-exact, reproducible") {
  const ModelSpec s = flipnet_spec(1.0);
  const SelfTestVector v = make_self_test(s);
  CHECK(v.steps == s.obs_len + 3);
  REQUIRE(v.inputs.size() == v.steps * s.obs_dim);
  CHECK(v.tolerance == 1e-4);
  for (size_t i = 0; i < v.inputs.size(); ++i) {
    const size_t f = i % s.obs_dim;
    const double x = (v.inputs[i] + s.input_shift[f]) * s.input_scale[f];
    CHECK(std::fabs(x) <= 1.0 + 1e-6);
    CHECK(v.inputs[i] == static_cast<double>(static_cast<float>(v.inputs[i])));
  }
  CHECK(make_self_test(s).inputs == v.inputs);

  ReferencePolicy replay(s);
  std::vector<double> action;
  for (uint32_t t = 0; t < v.steps; ++t)
    action = replay.step(std::vector<double>(v.inputs.begin() + t * s.obs_dim,
                                             v.inputs.begin() + (t + 1) * s.obs_dim));
  CHECK(action == v.expected);
}

TEST_CASE("a network that saturates its tanh on full-range inputs gets smaller ones") {
  const ModelSpec s = flipnet_spec(40.0);  // huge weights: tanh output pinned at +-1
  const SelfTestVector v = make_self_test(s);
  for (double a : v.expected) CHECK(std::fabs(a) < 0.995);
}

}  // namespace
}  // namespace flipnet::tools

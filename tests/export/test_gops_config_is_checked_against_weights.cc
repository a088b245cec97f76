// A GOPS run's config.json settles activations, limits and observation scaling, must agree with
// the weights, and is overridden by flags only with a warning.
#include <catch2/catch.hpp>

#include "tests/support/test_models.h"
#include "tools/common/tool_error.h"
#include "tools/export/model_detection.h"
#include "tools/export/reference_policy.h"

namespace flipnet::tools {
namespace {

using Catch::Matchers::Contains;

CheckpointSource run(const GopsConfig& config, TensorMap map) {
  CheckpointSource s = testing::source_of(std::move(map), "gops-run");
  s.gops = config;
  return s;
}

TensorMap mlp_map(uint32_t obs_dim = 4) {
  testing::Rng rng(61);
  return testing::gops_mlp_tensors(obs_dim, {8, 8}, 2, rng);
}

TEST_CASE("activations, limits, obs_scale/obs_shift come from config.json") {
  GopsConfig c = testing::gops_config("MLP", 4, {8, 8}, 2);
  c.hidden_activation = "elu";
  c.output_activation = "tanh";
  c.action_high = {2, 2};
  c.action_low = {-2, -2};
  c.obs_scale = {1, 2, 3, 4};
  c.obs_shift = {0, 0, 1, 0};
  const ModelSpec s = build_model_spec(run(c, mlp_map()), {}, nullptr);
  CHECK(s.policy[0].activation == blob::Activation::kElu);
  CHECK(s.policy[2].activation == blob::Activation::kTanh);
  CHECK(s.input_scale == c.obs_scale);
  CHECK(s.input_shift == c.obs_shift);
  CHECK(s.output_map == blob::OutputMap::kLimits);
  CHECK(s.source.iteration_file == "apprfunc_100.pkl");
}

TEST_CASE("flags override config.json with a warning") {
  GopsConfig c = testing::gops_config("MLP", 4, {8, 8}, 2);
  c.obs_scale = {1, 1, 1, 1};
  ExportOptions o;
  o.activation = blob::Activation::kTanh;
  o.obs_scale = std::vector<double>{2, 2, 2, 2};
  std::vector<std::string> warnings;
  const ModelSpec s = build_model_spec(run(c, mlp_map()), o, &warnings);
  CHECK(s.policy[0].activation == blob::Activation::kTanh);
  CHECK(s.input_scale == std::vector<double>{2, 2, 2, 2});
  REQUIRE(warnings.size() == 2);
  CHECK_THAT(warnings[0],
             Contains("--activation tanh overrides config.json policy_hidden_activation 'relu'"));
  CHECK_THAT(warnings[1], Contains("--obs-scale overrides config.json obs_scale"));
}

TEST_CASE("config sizes that do not match the weights are errors") {
  GopsConfig c = testing::gops_config("MLP", 4, {8, 16}, 2);
  CHECK_THROWS_WITH(build_model_spec(run(c, mlp_map()), {}, nullptr),
                    Contains("policy_hidden_sizes [8, 16]") && Contains("[8, 8]"));
  c = testing::gops_config("MLP", 5, {8, 8}, 2);
  CHECK_THROWS_WITH(build_model_spec(run(c, mlp_map()), {}, nullptr), Contains("obsv_dim 5"));
  c = testing::gops_config("MLP", 4, {8, 8}, 3);
  CHECK_THROWS_WITH(build_model_spec(run(c, mlp_map()), {}, nullptr), Contains("action_dim 3"));
  c = testing::gops_config("MLP", 4, {8, 8}, 2);
  c.obs_scale = {1, 2};
  CHECK_THROWS_WITH(build_model_spec(run(c, mlp_map()), {}, nullptr),
                    Contains("config.json obs_scale has 2"));
  c = testing::gops_config("LipsNet", 4, {8, 8}, 2);
  CHECK_THROWS_WITH(build_model_spec(run(c, mlp_map()), {}, nullptr),
                    Contains("policy_func_type 'LipsNet'") && Contains("DetermPolicy MLP"));
  c = testing::gops_config("MLP", 4, {8, 8}, 2);
  c.policy_func_name = "StochaPolicy";
  CHECK_THROWS_WITH(build_model_spec(run(c, mlp_map()), {}, nullptr), Contains("StochaPolicy"));
}

TEST_CASE("checkpoint limits and config limits must agree (to float32 precision)") {
  GopsConfig c = testing::gops_config("MLP", 4, {8, 8}, 2);
  c.action_high = {2.0000000001, 2};
  c.action_low = {-2, -2};
  CHECK_NOTHROW(build_model_spec(run(c, mlp_map()), {}, nullptr));
  c.action_high = {3, 2};
  CHECK_THROWS_WITH(build_model_spec(run(c, mlp_map()), {}, nullptr),
                    Contains("act_low_lim/act_high_lim") && Contains("disagree with config.json"));
}

TEST_CASE("FiniteHorizonPolicy's constant time input is folded into the first bias") {
  testing::Rng rng(62);
  const TensorMap map = testing::gops_mlp_tensors(4, {8}, 2, rng);  // 4 = obsv_dim 3 + 1
  GopsConfig c = testing::gops_config("MLP", 3, {8}, 2);
  c.policy_func_name = "FiniteHorizonPolicy";
  const ModelSpec s = build_model_spec(run(c, map), {}, nullptr);
  REQUIRE(s.obs_dim == 3);
  // Same output as the 4-input network fed (o, 1).
  ModelSpec full = s;
  full.policy[0].inputs = 4;
  full.policy[0].weight = map.at("policy.pi.0.weight").values;
  full.policy[0].bias = map.at("policy.pi.0.bias").values;
  full.obs_dim = 4;
  const std::vector<double> a = ReferencePolicy(s).step({0.1, -0.4, 0.7});
  const std::vector<double> b = ReferencePolicy(full).step({0.1, -0.4, 0.7, 1.0});
  CHECK(a[0] == Approx(b[0]).epsilon(1e-13));
  CHECK(a[1] == Approx(b[1]).epsilon(1e-13));
}

TEST_CASE("GOPS LipsNet: policy_eps, local K sizes and squash_action from the config") {
  testing::Rng rng(63);
  const TensorMap map = testing::lipsnet_tensors(3, {8}, 1, true, {6}, true, rng, "policy.");
  GopsConfig c = testing::gops_config("LipsNet", 3, {8}, 1);
  c.lips_eps = 1e-3;
  c.local_lips = true;
  c.lips_hidden_sizes = {6};
  c.squash_action = false;
  const ModelSpec s = build_model_spec(run(c, map), {}, nullptr);
  CHECK(s.lips_eps == 1e-3);
  CHECK(s.output_map == blob::OutputMap::kNone);
  c.local_lips = false;
  CHECK_THROWS_WITH(build_model_spec(run(c, map), {}, nullptr), Contains("policy_local_lips"));
  c.local_lips = true;
  c.lips_hidden_sizes = {7};
  CHECK_THROWS_WITH(build_model_spec(run(c, map), {}, nullptr),
                    Contains("policy_lips_hidden_sizes [7]"));
}

}  // namespace
}  // namespace flipnet::tools

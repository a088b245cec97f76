// runtime/self_test_budget.h: one step's multiply-adds from the shapes alone, and the bounds
// prepare_model applies before any self-test row runs, each refused just past its limit with a
// status that names the quantity, the value and the limit.
#include <catch2/catch.hpp>

#include <string>

#include "runtime/self_test_budget.h"

namespace flipnet {
namespace {

Model mlp(const std::vector<uint32_t>& widths) {
  Model m;
  m.obs_dim = widths.front();
  m.action_dim = widths.back();
  m.policy_layer_count = static_cast<uint32_t>(widths.size() - 1);
  for (uint32_t i = 0; i < m.policy_layer_count; ++i) {
    m.policy_layers[i].inputs = widths[i];
    m.policy_layers[i].outputs = widths[i + 1];
  }
  return m;
}

std::string text(const Status& s) {
  char buffer[256];
  return format_status(s, buffer, sizeof buffer);
}

TEST_CASE("one step's multiply-adds follow the filter, the layers and LipsNet's Jacobian") {
  Model flip = mlp({2, 64, 64, 1});  // the double-integrator FlipNet
  flip.architecture = blob::Architecture::kFlipNet;
  flip.filter = blob::FilterKind::kSpectral2d;
  flip.obs_len = 16;
  // 4 d, the row's FFT 4 d (log2 d + 1), 4 L (d/2 + 1), then the weights.
  CHECK(step_multiply_adds(flip) == 8 + 16 + 128 + (128 + 4096 + 64));
  flip.filter = blob::FilterKind::kTemporalFir;
  CHECK(step_multiply_adds(flip) == 8 + 32 + (128 + 4096 + 64));

  Model lips = mlp({5, 16, 3});
  lips.architecture = blob::Architecture::kLipsNet;
  lips.k_layer_count = 1;
  lips.k_layers[0].inputs = 5;
  lips.k_layers[0].outputs = 1;
  CHECK(step_multiply_adds(lips) == 20 + (80 + 48) * 4 + 5);
}

TEST_CASE("the row limit admits 8192 rows and refuses 8193 by name") {
  const Model small = mlp({2, 8, 1});
  CHECK(check_self_test_budget(small, kMaxSelfTestRows).ok());
  const Status over = check_self_test_budget(small, kMaxSelfTestRows + 1);
  CHECK(over.code == ErrorCode::kSelfTestTooLong);
  CHECK(text(over) ==
        "self-test is larger than the runtime runs at load (self-test rows 8193; the limit is "
        "8192)");
}

TEST_CASE("the work limit admits rows x step = 2^32 and refuses one multiply-add a row more") {
  // 4 + a multiply-adds a step for a single 1 -> a layer: 2^19 at a = 2^19 - 4.
  const Model at_limit = mlp({1, (1u << 19) - 4});
  REQUIRE(step_multiply_adds(at_limit) == uint64_t{1} << 19);
  CHECK(check_self_test_budget(at_limit, 8192).ok());
  const Model over_limit = mlp({1, (1u << 19) - 3});
  const Status over = check_self_test_budget(over_limit, 8192);
  CHECK(over.code == ErrorCode::kSelfTestTooLong);
  CHECK(text(over) ==
        "self-test is larger than the runtime runs at load (self-test multiply-adds (rows x step) "
        "4294975488; the limit is 4294967296)");
}

}  // namespace
}  // namespace flipnet

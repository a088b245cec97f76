// Each of the exporter's model limits (tools/export/model_limits.h) refuses the first value over
// it with a ToolError naming the quantity, the value and the limit; the largest real shapes, and
// a window of the runtime's full 4096 rows, pass; the self-test is sized obs_len + 3 rows.
#include <catch2/catch.hpp>

#include <string>

#include "tools/common/tool_error.h"
#include "tools/export/model_limits.h"
#include "tools/export/self_test.h"

namespace flipnet::tools {
namespace {

using blob::Architecture;

DenseSpec layer(uint32_t inputs, uint32_t outputs) {
  DenseSpec l;
  l.inputs = inputs;
  l.outputs = outputs;
  return l;
}

// Shapes only: the limits read no weight values. sizes = [obs_dim, hidden..., action_dim].
ModelSpec shaped(Architecture arch, uint32_t obs_len, const std::vector<uint32_t>& sizes) {
  ModelSpec s;
  s.architecture = arch;
  s.obs_len = obs_len;
  s.obs_dim = sizes.front();
  s.action_dim = sizes.back();
  if (arch == Architecture::kFlipNet) s.filter = blob::FilterKind::kSpectral2d;
  if (arch == Architecture::kLipsNet) s.lipschitz_k = blob::LipschitzK::kGlobal;
  for (size_t i = 0; i + 1 < sizes.size(); ++i) s.policy.push_back(layer(sizes[i], sizes[i + 1]));
  return s;
}

std::string refusal(const ModelSpec& s) {
  try {
    check_model_limits(s);
  } catch (const ToolError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("the largest real shapes and the runtime's longest window pass") {
  CHECK_NOTHROW(check_model_limits(shaped(Architecture::kFlipNet, 8, {348, 256, 256, 17})));
  CHECK_NOTHROW(check_model_limits(shaped(Architecture::kFlipNet, 128, {17, 256, 256, 6})));
  CHECK_NOTHROW(check_model_limits(shaped(Architecture::kFlipNet, 4096, {3, 8, 1})));
  CHECK_NOTHROW(check_model_limits(shaped(Architecture::kFlipNet, 4096, {17, 256, 256, 6})));
  CHECK_NOTHROW(check_model_limits(shaped(Architecture::kLipsNet, 1, {348, 256, 256, 17})));
  CHECK_NOTHROW(check_model_limits(shaped(Architecture::kMlp, 1, {26, 64, 64, 2})));
}

TEST_CASE("each model limit refuses the first value over it, naming it and the limit") {
  const std::pair<ModelSpec, std::string> cases[] = {
      {shaped(Architecture::kFlipNet, 4097, {3, 8, 1}), "obs_len 4097; the limit is 4096"},
      {shaped(Architecture::kMlp, 1, {16385, 1, 1}), "obs_dim 16385; the limit is 16384"},
      {shaped(Architecture::kMlp, 1, {1, 1, 16385}), "action_dim 16385; the limit is 16384"},
      {shaped(Architecture::kMlp, 1, {1, 16385, 1}),
       "policy layer 0 outputs 16385; the limit is 16384"},
      {shaped(Architecture::kMlp, 1, std::vector<uint32_t>(18, 4)),
       "policy layers 17; the limit is 16"},
      {shaped(Architecture::kFlipNet, 1024, {1025, 1, 1}),
       "window values (obs_len x obs_dim) 1049600; the limit is 1048576"},
      {shaped(Architecture::kMlp, 1, {1, 4097, 4096, 1}),
       "weights 16789505; the limit is 16777216"},
      {shaped(Architecture::kLipsNet, 1, {2048, 256, 256, 2}),
       "reference Jacobian multiply-adds (weights x obs_dim) 1209008128; the limit is 1073741824"},
      {shaped(Architecture::kLipsNet, 1, {4097, 1, 4096, 1}),
       "reference Jacobian values (layer outputs x obs_dim) 16781312; the limit is 16777216"},
      // Within every exporter limit, but obs_len + 3 rows of it over the runtime's self-test work.
      {shaped(Architecture::kFlipNet, 4096, {128, 512, 512, 8}),
       "the runtime self-tests at load: self-test is larger than the runtime runs at load "
       "(self-test multiply-adds (rows x step) "},
  };
  for (const auto& [spec, expected] : cases) {
    INFO(expected);
    const std::string message = refusal(spec);
    CHECK(message.find(expected) != std::string::npos);
    CHECK(message.find("the model is larger than the ") == 0);
  }
}

TEST_CASE("the self-test has obs_len + 3 rows, within the runtime's row limit at obs_len 4096") {
  CHECK(self_test_rows(shaped(Architecture::kMlp, 1, {3, 4, 1})) == 4);
  CHECK(self_test_rows(shaped(Architecture::kFlipNet, 16, {3, 4, 1})) == 19);
  CHECK(self_test_rows(shaped(Architecture::kFlipNet, kMaxObsLen, {3, 4, 1})) == 4099);
}

}  // namespace
}  // namespace flipnet::tools

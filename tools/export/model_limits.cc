#include "tools/export/model_limits.h"

#include <string>

#include "runtime/model.h"
#include "runtime/self_test_budget.h"
#include "tools/common/tool_error.h"
#include "tools/export/runtime_check.h"
#include "tools/export/self_test.h"

namespace flipnet::tools {
namespace {

void require_at_most(uint64_t value, uint64_t limit, const std::string& what) {
  if (value > limit)
    throw ToolError("the model is larger than the exporter builds: " + what + " " +
                    std::to_string(value) + "; the limit is " + std::to_string(limit));
}

void check_widths(const std::vector<DenseSpec>& layers, const char* network) {
  for (size_t i = 0; i < layers.size(); ++i) {
    const std::string layer = std::string(network) + " layer " + std::to_string(i);
    require_at_most(layers[i].inputs, kMaxWidth, layer + " inputs");
    require_at_most(layers[i].outputs, kMaxWidth, layer + " outputs");
  }
}

uint64_t weights(const std::vector<DenseSpec>& layers) {
  uint64_t sum = 0;
  for (const DenseSpec& l : layers) sum += uint64_t{l.inputs} * l.outputs;
  return sum;
}

// The runtime's Model with the shapes alone, for step_multiply_adds.
Model shapes_of(const ModelSpec& s) {
  Model m;
  m.architecture = s.architecture;
  m.obs_dim = s.obs_dim;
  m.obs_len = s.obs_len;
  m.action_dim = s.action_dim;
  m.filter = s.filter;
  m.lipschitz_k = s.lipschitz_k;
  m.policy_layer_count = static_cast<uint32_t>(s.policy.size());
  m.k_layer_count = static_cast<uint32_t>(s.k_net.size());
  for (size_t i = 0; i < s.policy.size(); ++i)
    m.policy_layers[i].inputs = s.policy[i].inputs,
    m.policy_layers[i].outputs = s.policy[i].outputs;
  for (size_t i = 0; i < s.k_net.size(); ++i)
    m.k_layers[i].inputs = s.k_net[i].inputs, m.k_layers[i].outputs = s.k_net[i].outputs;
  return m;
}

}  // namespace

void check_model_limits(const ModelSpec& s) {
  require_at_most(s.obs_len, kMaxObsLen, "obs_len");
  require_at_most(s.obs_dim, kMaxWidth, "obs_dim");
  require_at_most(s.action_dim, kMaxWidth, "action_dim");
  require_at_most(s.policy.size(), blob::kMaxLayers, "policy layers");
  require_at_most(s.k_net.size(), blob::kMaxLayers, "K layers");
  check_widths(s.policy, "policy");
  check_widths(s.k_net, "K");
  require_at_most(uint64_t{s.obs_len} * s.obs_dim, kMaxWindowValues,
                  "window values (obs_len x obs_dim)");
  require_at_most(weights(s.policy) + weights(s.k_net), kMaxWeights, "weights");
  if (s.architecture == blob::Architecture::kLipsNet) {
    require_at_most(weights(s.policy) * s.obs_dim, kMaxJacobianMultiplyAdds,
                    "reference Jacobian multiply-adds (weights x obs_dim)");
    for (const DenseSpec& l : s.policy)
      require_at_most(uint64_t{l.outputs} * s.obs_dim, kMaxJacobianValues,
                      "reference Jacobian values (layer outputs x obs_dim)");
  }
  const Status budget = check_self_test_budget(shapes_of(s), self_test_rows(s));
  if (!budget.ok())
    throw ToolError("the model is larger than the runtime self-tests at load: " +
                    status_text(budget));
}

}  // namespace flipnet::tools

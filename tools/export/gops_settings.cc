#include "tools/export/gops_settings.h"

#include "tools/common/tool_error.h"
#include "tools/export/activation_names.h"

namespace flipnet::tools {
namespace {

std::string sizes_text(const std::vector<int>& sizes) {
  std::string out = "[";
  for (size_t i = 0; i < sizes.size(); ++i) out += (i ? ", " : "") + std::to_string(sizes[i]);
  return out + "]";
}

std::vector<int> hidden_widths(const std::vector<DenseSpec>& layers) {
  std::vector<int> out;
  for (size_t i = 0; i + 1 < layers.size(); ++i) out.push_back(static_cast<int>(layers[i].outputs));
  return out;
}

void fold_constant_time_input(ModelSpec* spec) {
  DenseSpec& first = spec->policy.front();
  const uint32_t in = first.inputs;
  std::vector<double> weight;
  for (uint32_t r = 0; r < first.outputs; ++r) {
    for (uint32_t c = 0; c + 1 < in; ++c) weight.push_back(first.weight[r * in + c]);
    first.bias[r] += first.weight[r * in + in - 1];  // virtual_t = 1
  }
  first.weight = std::move(weight);
  first.inputs = in - 1;
}

}  // namespace

std::optional<blob::Activation> gops_activation(const std::string& name, const char* key) {
  if (name.empty()) return std::nullopt;
  return parse_activation(name, std::string("config.json ") + key);
}

void check_gops_layout(const GopsConfig& c, const KeyLayout& layout) {
  const bool stochastic = layout.kind == LayoutKind::kStochastic;
  const bool mlp =
      layout.kind == LayoutKind::kGopsMlp || layout.kind == LayoutKind::kMlp || stochastic;
  const bool lips = layout.kind == LayoutKind::kGopsLipsNet;
  if ((c.policy_func_type == "MLP" && !mlp) || (c.policy_func_type == "LipsNet" && !lips) ||
      (!mlp && !lips))
    throw ToolError("config.json says policy_func_type '" + c.policy_func_type +
                    "' but the checkpoint keys are a " + describe_layout(layout));
  if (c.policy_func_type != "MLP" && c.policy_func_type != "LipsNet")
    throw ToolError("config.json policy_func_type '" + c.policy_func_type +
                    "' is not supported (MLP or LipsNet)");
  if (c.policy_func_name == "StochaPolicy" || stochastic) {
    const std::string std_type = c.std_type.empty() ? "mlp_shared" : c.std_type;  // GOPS default
    if (c.policy_func_name != "StochaPolicy" || !stochastic || std_type != layout.head)
      throw ToolError("config.json says policy_func_name '" + c.policy_func_name + "'" +
                      (c.policy_func_name == "StochaPolicy" ? " with std_type " + std_type : "") +
                      " but the checkpoint keys are a " + describe_layout(layout));
    return;
  }
  const bool ok =
      c.policy_func_name == "DetermPolicy" || (mlp && c.policy_func_name == "FiniteHorizonPolicy");
  if (!ok)
    throw ToolError("config.json policy_func_name '" + c.policy_func_name + "' (" +
                    c.policy_func_type +
                    ") is not supported: the runtime runs DetermPolicy, StochaPolicy's mean (and "
                    "MLP FiniteHorizonPolicy)");
}

void apply_gops_shapes(const GopsConfig& c, ModelSpec* spec) {
  if (c.policy_func_name == "FiniteHorizonPolicy") {
    const uint32_t in = spec->policy.front().inputs;
    if (c.obs_dim > 0 && in != static_cast<uint32_t>(c.obs_dim) + 1)
      throw ToolError("FiniteHorizonPolicy takes obsv_dim + 1 inputs (" +
                      std::to_string(c.obs_dim + 1) + ") but its first layer '" +
                      spec->policy.front().source + "' takes " + std::to_string(in));
    if (in < 2) throw ToolError("FiniteHorizonPolicy's first layer has no observation inputs");
    fold_constant_time_input(spec);
  }
  if (!c.hidden_sizes.empty() && c.hidden_sizes != hidden_widths(spec->policy))
    throw ToolError("config.json policy_hidden_sizes " + sizes_text(c.hidden_sizes) +
                    " does not match the checkpoint's hidden layers " +
                    sizes_text(hidden_widths(spec->policy)));
  if (c.obs_dim > 0 && spec->policy.front().inputs != static_cast<uint32_t>(c.obs_dim))
    throw ToolError("config.json obsv_dim " + std::to_string(c.obs_dim) + " does not match '" +
                    spec->policy.front().source + "', which takes " +
                    std::to_string(spec->policy.front().inputs) + " inputs");
  if (c.action_dim > 0 && spec->policy.back().outputs != static_cast<uint32_t>(c.action_dim))
    throw ToolError("config.json action_dim " + std::to_string(c.action_dim) + " does not match '" +
                    spec->policy.back().source + "', which gives " +
                    std::to_string(spec->policy.back().outputs) + " outputs");
  if (spec->architecture != blob::Architecture::kLipsNet) return;
  const bool local = spec->lipschitz_k == blob::LipschitzK::kLocal;
  if (c.local_lips && *c.local_lips != local)
    throw ToolError(std::string("config.json policy_local_lips is ") +
                    (*c.local_lips ? "true" : "false") + " but the checkpoint has a " +
                    (local ? "local K network (pi.K.K.{2j})" : "global K (pi.K.K)"));
  if (local && !c.lips_hidden_sizes.empty() && c.lips_hidden_sizes != hidden_widths(spec->k_net))
    throw ToolError("config.json policy_lips_hidden_sizes " + sizes_text(c.lips_hidden_sizes) +
                    " does not match the checkpoint's K network " +
                    sizes_text(hidden_widths(spec->k_net)));
}

}  // namespace flipnet::tools

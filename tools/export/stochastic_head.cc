#include "tools/export/stochastic_head.h"

#include "tools/common/tool_error.h"

namespace flipnet::tools {

std::string keep_mean_rows(std::vector<DenseSpec>* policy, const std::string& why) {
  DenseSpec& last = policy->back();
  if (last.outputs % 2 != 0)
    throw ToolError("layer '" + last.source + "' gives " + std::to_string(last.outputs) +
                    " outputs, an odd number: not a mean and log-std of equal size (" + why + ")");
  const uint32_t half = last.outputs / 2;
  last.weight.resize(size_t{half} * last.inputs);  // row-major: the first `half` rows
  last.bias.resize(half);
  const std::string description = "the mean: the first " + std::to_string(half) + " of the " +
                                  std::to_string(last.outputs) + " outputs of '" + last.source +
                                  "' (the log-std half is dropped; " + why + ")";
  last.outputs = half;
  return description;
}

std::string stochastic_distribution(const GopsConfig* gops, const ModuleTree& modules,
                                    const std::string& prefix) {
  if (gops != nullptr && !gops->act_distribution.empty())
    return gops->act_distribution == "default" ? "GaussDistribution" : gops->act_distribution;
  const std::string path = prefix.empty() ? "" : prefix.substr(0, prefix.size() - 1);
  const auto module = modules.find(path);
  if (module == modules.end()) return "";
  const auto cls = module->second.texts.find("action_distribution_cls");
  if (cls == module->second.texts.end()) return "";
  const size_t space = cls->second.rfind(' ');
  return space == std::string::npos ? cls->second : cls->second.substr(space + 1);
}

}  // namespace flipnet::tools

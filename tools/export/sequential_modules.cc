#include "tools/export/sequential_modules.h"

#include <algorithm>

#include "tools/common/tool_error.h"
#include "tools/export/activation_names.h"
#include "tools/export/number_format.h"

namespace flipnet::tools {
namespace {

const char kSequential[] = "torch.nn.modules.container Sequential";
const char kLinear[] = "torch.nn.modules.linear Linear";

bool is_identity_at_inference(const std::string& class_name) {
  return class_name == "torch.nn.modules.dropout Dropout" ||
         class_name == "torch.nn.modules.dropout AlphaDropout" ||
         class_name == "torch.nn.modules.linear Identity";
}

std::string child_path(const std::string& container, const std::string& name) {
  return container.empty() ? name : container + "." + name;
}

// An attribute the runtime fixes must have its value ("negative_slope" 0.01); absent is fine
// (older PyTorch versions store fewer attributes).
void require_number(const ModuleRecord& m, const std::string& path, const char* attribute,
                    double value) {
  const auto it = m.numbers.find(attribute);
  if (it != m.numbers.end() && it->second != value)
    throw ToolError("module '" + path + "' (" + m.class_name + ") has " + attribute + " " +
                    format_number(it->second) + "; the runtime computes " + attribute + " " +
                    format_number(value) + " only");
}

blob::Activation module_activation(const ModuleRecord& m, const std::string& path) {
  const std::optional<blob::Activation> a = activation_of_torch_class(m.class_name);
  if (!a)
    throw ToolError("module '" + path + "' is " + m.class_name +
                    ", which the runtime does not compute (between nn.Linear layers it runs "
                    "ReLU LeakyReLU ELU SELU GELU SiLU Tanh Sigmoid Softplus Identity, and "
                    "Dropout as the identity)");
  require_number(m, path, "negative_slope", 0.01);
  if (*a == blob::Activation::kElu) require_number(m, path, "alpha", 1.0);
  if (*a == blob::Activation::kSoftplus) {
    require_number(m, path, "beta", 1.0);
    require_number(m, path, "threshold", 20.0);
  }
  const auto approximate = m.texts.find("approximate");
  if (approximate != m.texts.end() && approximate->second != "none")
    throw ToolError("module '" + path + "' (" + m.class_name + ") has approximate='" +
                    approximate->second + "'; the runtime computes the exact erf GELU only");
  return *a;
}

}  // namespace

std::optional<std::vector<blob::Activation>> sequential_activations(
    const ModuleTree& modules, const std::string& container,
    const std::vector<int>& linear_indices) {
  const auto found = modules.find(container);
  if (found == modules.end() || found->second.class_name != kSequential) return std::nullopt;
  const std::vector<std::string>& children = found->second.children;
  std::vector<blob::Activation> after(linear_indices.size(), blob::Activation::kIdentity);
  std::vector<std::string> set_by(linear_indices.size());
  int layer = -1;  // the last Linear seen
  for (size_t i = 0; i < children.size(); ++i) {
    const std::string path = child_path(container, children[i]);
    const auto child = modules.find(path);
    if (child == modules.end()) throw ToolError("module '" + path + "' has no record");
    const ModuleRecord& m = child->second;
    const bool is_layer = std::find(linear_indices.begin(), linear_indices.end(),
                                    static_cast<int>(i)) != linear_indices.end();
    if (is_layer) {
      if (m.class_name != kLinear)
        throw ToolError("module '" + path + "' is " + m.class_name + ", not nn.Linear");
      ++layer;
      continue;
    }
    if (is_identity_at_inference(m.class_name)) continue;
    const blob::Activation a = module_activation(m, path);
    if (layer < 0)
      throw ToolError("module '" + path + "' (" + m.class_name +
                      ") comes before the first nn.Linear of '" + container +
                      "'; the runtime applies activations after layers only");
    if (!set_by[layer].empty())
      throw ToolError("modules '" + set_by[layer] + "' and '" + path +
                      "' are two activations after one nn.Linear; the runtime applies one");
    after[layer] = a;
    set_by[layer] = path;
  }
  return after;
}

}  // namespace flipnet::tools

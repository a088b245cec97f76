#include "tools/export/dense_chain.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <string_view>

#include "tools/common/tool_error.h"
#include "tools/export/sequential_modules.h"
#include "tools/export/spectral_norm.h"
#include "tools/export/tensor_access.h"

namespace flipnet::tools {
namespace {

// key = prefix + index + "." + param; false if it is not of that form.
bool split_key(const std::string& key, const std::string& prefix, int* index, std::string* param) {
  if (key.compare(0, prefix.size(), prefix) != 0) return false;
  size_t pos = prefix.size();
  const size_t digits_start = pos;
  while (pos < key.size() && std::isdigit(static_cast<unsigned char>(key[pos]))) ++pos;
  if (pos == digits_start || pos - digits_start > 6 || pos >= key.size() || key[pos] != '.')
    return false;
  *index = std::stoi(key.substr(digits_start, pos - digits_start));
  *param = key.substr(pos + 1);
  return true;
}

bool is_weight_param(std::string_view p) {
  return p == "weight" || p == "weight_orig" || p == "parametrizations.weight.original";
}

bool is_known_param(const std::string& p) {
  return is_weight_param(p) || p == "bias" || p == "weight_u" || p == "weight_v" ||
         p == "parametrizations.weight.0._u" || p == "parametrizations.weight.0._v";
}

DenseSpec read_layer(const TensorMap& tensors, const std::string& base, bool* spectral) {
  DenseSpec layer;
  layer.source = base;
  std::string orig_key, u_key, v_key;
  if (has_tensor(tensors, base + ".weight_orig")) {
    orig_key = base + ".weight_orig", u_key = base + ".weight_u", v_key = base + ".weight_v";
  } else if (has_tensor(tensors, base + ".parametrizations.weight.original")) {
    orig_key = base + ".parametrizations.weight.original";
    u_key = base + ".parametrizations.weight.0._u";
    v_key = base + ".parametrizations.weight.0._v";
  }
  const Tensor& w = get_tensor(tensors, orig_key.empty() ? base + ".weight" : orig_key);
  if (w.shape.size() != 2 || w.shape[0] <= 0 || w.shape[1] <= 0)
    throw ToolError("tensor '" + (orig_key.empty() ? base + ".weight" : orig_key) + "' has shape " +
                    shape_text(w.shape) + ", expected (outputs, inputs) of an nn.Linear");
  layer.outputs = static_cast<uint32_t>(w.shape[0]);
  layer.inputs = static_cast<uint32_t>(w.shape[1]);
  if (orig_key.empty()) {
    layer.weight = w.values;
  } else {
    const Tensor& u = get_tensor(tensors, u_key);
    const Tensor& v = get_tensor(tensors, v_key);
    layer.weight = fold_spectral_norm(w, u, v, orig_key);
    *spectral = true;
  }
  if (has_tensor(tensors, base + ".bias")) {
    layer.bias = get_vector(tensors, base + ".bias", w.shape[0]);
  } else {
    layer.bias.assign(layer.outputs, 0.0);  // nn.Linear(bias=False)
  }
  return layer;
}

}  // namespace

bool is_dense_chain_weight(const std::string& key, size_t prefix_size) {
  size_t pos = prefix_size;
  while (pos < key.size() && std::isdigit(static_cast<unsigned char>(key[pos]))) ++pos;
  if (pos == prefix_size || pos - prefix_size > 6 || pos >= key.size() || key[pos] != '.')
    return false;
  return is_weight_param(std::string_view(key).substr(pos + 1));
}

std::vector<std::string> dense_chain_keys(const TensorMap& tensors, const std::string& prefix) {
  std::vector<std::string> keys;
  for (auto it = tensors.lower_bound(prefix); it != tensors.end(); ++it) {
    if (it->first.compare(0, prefix.size(), prefix) != 0) break;
    int index = 0;
    std::string param;
    if (split_key(it->first, prefix, &index, &param)) keys.push_back(it->first);
  }
  return keys;
}

namespace {

// What a module with parameters at a Sequential index is, when it is not an nn.Linear.
std::string other_module_kind(const TensorMap& tensors, const std::string& base,
                              const std::vector<std::string>& params) {
  const auto has = [&](const char* p) {
    return std::find(params.begin(), params.end(), p) != params.end();
  };
  if (has("running_mean") || has("running_var")) return "BatchNorm";
  const auto weight = tensors.find(base + ".weight");
  const bool vector_weight = weight != tensors.end() && weight->second.shape.size() == 1;
  if (vector_weight && params.size() == 1) return "PReLU";
  if (vector_weight && has("bias") && params.size() == 2) return "LayerNorm";
  return "a module with parameters";
}

}  // namespace

DenseChain read_dense_chain(const TensorMap& tensors, const std::string& prefix,
                            const ModuleTree* modules) {
  std::map<int, std::vector<std::string>> params;  // index -> parameter names
  for (const std::string& key : dense_chain_keys(tensors, prefix)) {
    int index = 0;
    std::string param;
    split_key(key, prefix, &index, &param);
    params[index].push_back(param);
  }
  DenseChain chain;
  for (const auto& [index, names] : params) {
    const std::string base = prefix + std::to_string(index);
    const auto weight = tensors.find(base + ".weight");
    const bool linear = std::all_of(names.begin(), names.end(), is_known_param) &&
                        std::any_of(names.begin(), names.end(), is_weight_param) &&
                        (weight == tensors.end() || weight->second.shape.size() == 2);
    if (!linear) {
      const std::string kind = other_module_kind(tensors, base, names);
      const std::string key = kind == "BatchNorm" ? "running_mean" : names.front();
      throw ToolError(kind + " at " + base + " (key '" + base + "." + key +
                      "') is not supported: the exporter reads nn.Linear layers (weight, bias, "
                      "spectral-norm weight_orig/weight_u/weight_v) with parameter-free modules "
                      "(activations, Dropout) between");
    }
    DenseSpec layer = read_layer(tensors, base, &chain.spectral_norm);
    if (!chain.layers.empty() && layer.inputs != chain.layers.back().outputs)
      throw ToolError("layer '" + layer.source + "' takes " + std::to_string(layer.inputs) +
                      " inputs but '" + chain.layers.back().source + "' gives " +
                      std::to_string(chain.layers.back().outputs));
    chain.layers.push_back(std::move(layer));
    chain.indices.push_back(index);
  }
  if (chain.layers.empty()) throw ToolError("no nn.Linear layers under '" + prefix + "'");

  const std::string container = prefix.empty() ? "" : prefix.substr(0, prefix.size() - 1);
  if (modules != nullptr) {
    if (auto acts = sequential_activations(*modules, container, chain.indices)) {
      chain.module_activations = std::move(*acts);
      return chain;
    }
  }
  const std::string unknown =
      "; a state dict cannot tell what the parameter-free modules are: save the whole module "
      "(torch.save(model)) so their classes are known";
  if (chain.indices.front() != 0)
    throw ToolError("the first nn.Linear under '" + prefix + "' is module " +
                    std::to_string(chain.indices.front()) +
                    ", not 0: modules before it have no "
                    "parameters (Dropout? an activation of the input?)" +
                    unknown);
  for (size_t i = 1; i < chain.indices.size(); ++i) {
    if (chain.indices[i] == chain.indices[i - 1] + 1)
      throw ToolError("nn.Linear module " + prefix + std::to_string(chain.indices[i]) +
                      " directly follows nn.Linear module " + prefix +
                      std::to_string(chain.indices[i - 1]) +
                      ": in an nn.Sequential nothing is between them, in an nn.ModuleList the "
                      "forward decides" +
                      unknown);
  }
  return chain;
}

}  // namespace flipnet::tools

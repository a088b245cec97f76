#include "tools/export/dense_chain.h"

#include <cctype>
#include <map>

#include "tools/common/tool_error.h"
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

bool is_weight_param(const std::string& p) {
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

bool has_dense_chain(const TensorMap& tensors, const std::string& prefix) {
  for (auto it = tensors.lower_bound(prefix); it != tensors.end(); ++it) {
    if (it->first.compare(0, prefix.size(), prefix) != 0) break;
    int index = 0;
    std::string param;
    if (split_key(it->first, prefix, &index, &param) && is_weight_param(param)) return true;
  }
  return false;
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

DenseChain read_dense_chain(const TensorMap& tensors, const std::string& prefix) {
  std::map<int, bool> modules;  // index -> has a weight
  for (const std::string& key : dense_chain_keys(tensors, prefix)) {
    int index = 0;
    std::string param;
    split_key(key, prefix, &index, &param);
    if (!is_known_param(param))
      throw ToolError("unsupported parameter '" + key +
                      "': the exporter reads nn.Linear layers (weight, bias, spectral-norm "
                      "weight_orig/weight_u/weight_v) in an nn.Sequential only");
    modules[index] = modules[index] || is_weight_param(param);
  }
  DenseChain chain;
  int expected = 0;
  for (const auto& [index, has_weight] : modules) {
    if (index != expected || !has_weight)
      throw ToolError("layers under '" + prefix + "': found module " + std::to_string(index) +
                      (has_weight ? "" : " without a weight") + " where nn.Linear " +
                      std::to_string(expected) +
                      " was expected (Linear at 0, 2, 4, ... with parameter-free activations "
                      "between)");
    DenseSpec layer = read_layer(tensors, prefix + std::to_string(index), &chain.spectral_norm);
    if (!chain.layers.empty() && layer.inputs != chain.layers.back().outputs)
      throw ToolError("layer '" + layer.source + "' takes " + std::to_string(layer.inputs) +
                      " inputs but '" + chain.layers.back().source + "' gives " +
                      std::to_string(chain.layers.back().outputs));
    chain.layers.push_back(std::move(layer));
    expected += 2;
  }
  if (chain.layers.empty()) throw ToolError("no nn.Linear layers under '" + prefix + "'");
  return chain;
}

}  // namespace flipnet::tools

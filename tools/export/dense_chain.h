// The nn.Linear layers of an nn.Sequential stored under one key prefix, as FlipNet, LipsNet and
// GOPS build them: Linear at indices 0, 2, 4, ... with an activation module (no parameters)
// between, or with wider gaps of parameter-free modules (Linear, ReLU, Dropout, Linear, ...).
// Spectrally normalized layers (weight_orig/weight_u/weight_v or
// parametrizations.weight.original/0._u/0._v) are folded. Activations are set by the caller,
// from the module classes when a whole-module pickle gave them (sequential_modules.h).
#pragma once

#include <string>
#include <vector>

#include "tools/export/checkpoint/module_tree.h"
#include "tools/export/checkpoint/tensor.h"
#include "tools/export/model_spec.h"

namespace flipnet::tools {

// Is `key` its first `prefix_size` bytes + "<digits>.weight" (or a spectral-norm weight)? Costs
// the digits and the weight's name, never the prefix, so every prefix of a key can be asked.
bool is_dense_chain_weight(const std::string& key, size_t prefix_size);

// Every key of the form prefix + "<digits>." + anything.
std::vector<std::string> dense_chain_keys(const TensorMap& tensors, const std::string& prefix);

struct DenseChain {
  std::vector<DenseSpec> layers;
  std::vector<int> indices;    // each layer's index in the Sequential
  bool spectral_norm = false;  // at least one layer was spectrally normalized
  // The activation after each layer, from the module classes (empty without them).
  std::vector<blob::Activation> module_activations;
};

// Reads and checks the chain: every module with parameters is an nn.Linear (a PReLU, BatchNorm
// or LayerNorm in between is an error naming it and its key), each layer's inputs equal the
// previous outputs. Without module classes (a state dict) the first Linear must be module 0 and
// two Linear layers may not be adjacent (an nn.ModuleList's forward is unknown); with them
// (`modules` holds an nn.Sequential at the prefix) whatever the classes say is checked instead.
DenseChain read_dense_chain(const TensorMap& tensors, const std::string& prefix,
                            const ModuleTree* modules = nullptr);

}  // namespace flipnet::tools

// The nn.Linear layers of an nn.Sequential stored under one key prefix, as FlipNet, LipsNet and
// GOPS build them: Linear at indices 0, 2, 4, ... with an activation module (no parameters)
// between. Spectrally normalized layers (weight_orig/weight_u/weight_v or
// parametrizations.weight.original/0._u/0._v) are folded. Activations are set by the caller.
#pragma once

#include <string>
#include <vector>

#include "tools/export/checkpoint/tensor.h"
#include "tools/export/model_spec.h"

namespace flipnet::tools {

// Does some key look like prefix + "<digits>.weight" (or a spectral-norm weight)?
bool has_dense_chain(const TensorMap& tensors, const std::string& prefix);

// Every key of the form prefix + "<digits>." + anything.
std::vector<std::string> dense_chain_keys(const TensorMap& tensors, const std::string& prefix);

struct DenseChain {
  std::vector<DenseSpec> layers;
  bool spectral_norm = false;  // at least one layer was spectrally normalized
};

// Reads and checks the chain: known parameter names only, Linear indices 0, 2, 4, ..., each
// layer's inputs equal to the previous outputs. Throws ToolError naming the key.
DenseChain read_dense_chain(const TensorMap& tensors, const std::string& prefix);

}  // namespace flipnet::tools

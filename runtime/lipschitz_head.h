// LipsNet: action = K(x) * f(x) / (||J_f(x)||_F + eps). The Jacobian of the whole f network is
// built row by row in reverse mode (one vector-Jacobian product per action), which costs
// action_dim passes of the layer sizes instead of obs_dim.
#pragma once

#include <cstdint>

#include "runtime/arena.h"
#include "runtime/model.h"

namespace flipnet {

class LipschitzHead {
 public:
  Status init(const Model& model, Arena& arena);
  // Writes action_dim raw outputs (before the output map) for the network input x.
  void evaluate(const float* x, float* out);

 private:
  float local_k(const float* x);

  const Model* model_ = nullptr;
  float* pre_ = nullptr;     // pre-activations of every f layer, concatenated
  float* slopes_ = nullptr;  // act'(pre), same layout
  float* row_ = nullptr;     // a Jacobian row being carried back (widest layer)
  float* row_next_ = nullptr;
  float* ping_ = nullptr;  // K network scratch
  float* pong_ = nullptr;
  uint32_t offsets_[blob::kMaxLayers] = {};
};

}  // namespace flipnet

// Observation -> network input -> normalized window row (docs/policy-semantics.md section 1).
#pragma once

#include "runtime/model.h"

namespace flipnet {

// x = (observation + shift) * scale: what the PyTorch network saw.
void to_network_input(const Model& model, const float* observation, float* x);

// row = norm(x) over obs_dim (LayerNorm, or BatchNorm folded to an affine map), or a copy.
// `x` and `row` may be the same buffer.
void normalize_row(const Model& model, const float* x, float* row);

}  // namespace flipnet

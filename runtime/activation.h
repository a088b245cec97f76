// Element-wise hidden and output activations, and their derivatives for LipsNet's Jacobian.
// Definitions follow PyTorch (docs/policy-semantics.md section 6).
#pragma once

#include <cstdint>

#include "runtime/blob_format.h"

namespace flipnet {

bool is_known_activation(uint32_t value);
const char* activation_name(blob::Activation activation);

// values[i] = act(values[i]).
void apply_activation(blob::Activation activation, float* values, uint32_t count);

// slope[i] = act'(pre[i]), given the pre-activations `pre` and the activated `post` (= act(pre)).
// ReLU'(0) = 0, as autograd.
void activation_slope(blob::Activation activation, const float* pre, const float* post,
                      float* slope, uint32_t count);

}  // namespace flipnet

// torch.nn.utils.spectral_norm (and parametrizations.spectral_norm) in eval mode: no power
// iteration, weight = weight_orig / sigma with sigma = u^T W v from the stored u and v, W being
// weight_orig reshaped to (out, -1). Folded at export, so the runtime sees a plain weight.
#pragma once

#include <string>
#include <vector>

#include "tools/export/checkpoint/tensor.h"

namespace flipnet::tools {

// sigma = u . (W v); throws ToolError (naming `name`) on mismatched sizes or sigma 0 / non-finite.
double spectral_norm_sigma(const Tensor& weight_orig, const Tensor& u, const Tensor& v,
                           const std::string& name);

// weight_orig / sigma, row-major with weight_orig's layout.
std::vector<double> fold_spectral_norm(const Tensor& weight_orig, const Tensor& u, const Tensor& v,
                                       const std::string& name);

}  // namespace flipnet::tools

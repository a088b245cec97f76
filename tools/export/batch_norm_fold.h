// BatchNorm1d in eval as the affine map x * scale + shift:
// scale = w / sqrt(running_var + eps), shift = b - running_mean * scale (eps 1e-5, PyTorch's).
#pragma once

#include <vector>

namespace flipnet::tools {

struct AffineFold {
  std::vector<double> scale;
  std::vector<double> shift;
};

AffineFold fold_batch_norm(const std::vector<double>& weight, const std::vector<double>& bias,
                           const std::vector<double>& running_mean,
                           const std::vector<double>& running_var, double eps);

}  // namespace flipnet::tools

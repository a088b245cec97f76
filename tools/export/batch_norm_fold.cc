#include "tools/export/batch_norm_fold.h"

#include <cmath>

namespace flipnet::tools {

AffineFold fold_batch_norm(const std::vector<double>& weight, const std::vector<double>& bias,
                           const std::vector<double>& running_mean,
                           const std::vector<double>& running_var, double eps) {
  AffineFold fold;
  for (size_t i = 0; i < weight.size(); ++i) {
    const double s = weight[i] / std::sqrt(running_var[i] + eps);
    fold.scale.push_back(s);
    fold.shift.push_back(bias[i] - running_mean[i] * s);
  }
  return fold;
}

}  // namespace flipnet::tools

#include "runtime/input_stage.h"

#include <cmath>

namespace flipnet {

void to_network_input(const Model& model, const float* observation, float* x) {
  for (uint32_t i = 0; i < model.obs_dim; ++i) {
    float v = observation[i];
    if (model.input_shift != nullptr) v += model.input_shift[i];
    if (model.input_scale != nullptr) v *= model.input_scale[i];
    x[i] = v;
  }
}

void normalize_row(const Model& model, const float* x, float* row) {
  const uint32_t n = model.obs_dim;
  switch (model.input_norm) {
    case blob::InputNorm::kNone:
      if (row != x) {
        for (uint32_t i = 0; i < n; ++i) row[i] = x[i];
      }
      return;
    case blob::InputNorm::kAffine:
      for (uint32_t i = 0; i < n; ++i) row[i] = x[i] * model.norm_scale[i] + model.norm_shift[i];
      return;
    case blob::InputNorm::kLayerNorm: {
      // Two passes in double: the mean and the biased variance, as torch.nn.LayerNorm.
      double mean = 0.0;
      for (uint32_t i = 0; i < n; ++i) mean += x[i];
      mean /= n;
      double variance = 0.0;
      for (uint32_t i = 0; i < n; ++i) variance += (x[i] - mean) * (x[i] - mean);
      variance /= n;
      const double inv_std = 1.0 / std::sqrt(variance + static_cast<double>(model.norm_eps));
      for (uint32_t i = 0; i < n; ++i) {
        const float z = static_cast<float>((x[i] - mean) * inv_std);
        row[i] = z * model.norm_scale[i] + model.norm_shift[i];
      }
      return;
    }
  }
}

}  // namespace flipnet

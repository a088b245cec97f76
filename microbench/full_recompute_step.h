// A FlipNet step as a naive streaming implementation computes it: shift the raw window, run the
// full rfft2/irfft2 (FullRecomputeFilter), then the same MLP as the runtime (its DenseLayers).
// For the sweep's models only: no input scale, no norm, newest-first window padded with the
// first row, no output map.
#pragma once

#include <vector>

#include "microbench/full_recompute_filter.h"
#include "microbench/stream_window.h"
#include "runtime/mlp.h"
#include "runtime/model.h"
#include "tools/export/model_spec.h"

namespace flipnet::microbench {

class FullRecomputeStep {
 public:
  FullRecomputeStep(const tools::ModelSpec& spec, const Model& model)
      : model_(model),
        filter_(spec.kernel, model.obs_len, model.obs_dim),
        window_(model.obs_len, model.obs_dim),
        row_(model.obs_dim),
        ping_(model.widest_layer()),
        pong_(model.widest_layer()) {}

  // False when the model is not one this shortcut implements.
  bool ok() const {
    return filter_.ok() && model_.input_scale == nullptr && model_.input_shift == nullptr &&
           model_.input_norm == blob::InputNorm::kNone &&
           model_.window_order == blob::WindowOrder::kNewestFirst &&
           model_.window_pad == blob::WindowPad::kFirst &&
           model_.output_map == blob::OutputMap::kNone;
  }

  void step(const float* observation, float* action) {
    window_.push(observation);
    filter_.apply(window_.data(), row_.data());
    const float* y = run_mlp(model_.policy_layers, model_.policy_layer_count, row_.data(),
                             ping_.data(), pong_.data());
    for (uint32_t i = 0; i < model_.action_dim; ++i) action[i] = y[i];
  }

 private:
  const Model& model_;
  FullRecomputeFilter filter_;
  StreamWindow window_;
  std::vector<float> row_;
  std::vector<float> ping_;
  std::vector<float> pong_;
};

}  // namespace flipnet::microbench

// BlobView -> Model: the prepare step. Checks that the records describe one consistent network
// (enums known, layer chain shapes, every tensor the architecture needs present with the right
// shape) and resolves them into pointers to the weights in place. A Model is read-only: it never
// changes after prepare, so several Policies may share one.
#pragma once

#include <cstddef>
#include <cstdint>

#include "runtime/blob_view.h"
#include "runtime/dense_layer.h"
#include "runtime/status.h"

namespace flipnet {

struct Model {
  blob::Architecture architecture = blob::Architecture::kMlp;
  blob::SourceArchitecture source_architecture = blob::SourceArchitecture::kMlp;
  uint32_t obs_dim = 0;
  uint32_t obs_len = 1;
  uint32_t action_dim = 0;
  blob::FilterKind filter = blob::FilterKind::kNone;
  blob::InputNorm input_norm = blob::InputNorm::kNone;
  blob::WindowOrder window_order = blob::WindowOrder::kOldestFirst;
  blob::WindowPad window_pad = blob::WindowPad::kZeros;
  blob::OutputMap output_map = blob::OutputMap::kNone;
  blob::LipschitzK lipschitz_k = blob::LipschitzK::kNone;
  float lips_eps = 0.0f;
  float norm_eps = 0.0f;
  float self_test_tolerance = 0.0f;

  const float* input_scale = nullptr;  // obs_dim, or null for 1
  const float* input_shift = nullptr;  // obs_dim, or null for 0
  const float* norm_scale = nullptr;   // obs_dim, with input_norm
  const float* norm_shift = nullptr;
  const float* spectral_kernel = nullptr;  // obs_len x (obs_dim/2+1) complex, kSpectral2d
  const float* temporal_taps = nullptr;    // obs_len x obs_dim, kTemporalFir
  const float* action_low = nullptr;       // action_dim, kLimits
  const float* action_high = nullptr;
  float lipschitz_constant = 0.0f;  // kGlobal

  DenseLayer policy_layers[blob::kMaxLayers];
  uint32_t policy_layer_count = 0;
  DenseLayer k_layers[blob::kMaxLayers];  // kLocal
  uint32_t k_layer_count = 0;

  TensorView self_test_input;  // record null if the blob has none
  TensorView self_test_output;

  uint32_t widest_layer() const;  // max outputs over all layers, and obs_dim
};

// Validates `view` as a model and fills `out`; pointers refer into the view's bytes.
Status prepare_model(const BlobView& view, Model* out);

}  // namespace flipnet

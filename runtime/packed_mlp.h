// The policy's MLP as the step runs it: every layer panel-packed in the arena
// (runtime/packed_layer.h) and, for a 2-D spectral model, the first layer folded with the inverse
// FFT (runtime/inverse_fft_fold.h) so it reads the filtered spectrum. Two ping-pong buffers as
// wide as the widest padded layer carry the activations.
#pragma once

#include <cstdint>

#include "runtime/arena.h"
#include "runtime/blob_format.h"
#include "runtime/model.h"
#include "runtime/packed_layer.h"
#include "runtime/status.h"

namespace flipnet {

class PackedMlp {
 public:
  // Packs model.policy_layers. With `spectral_input` the first layer takes the 2 * (obs_dim/2+1)
  // floats of the filtered spectrum instead of the filtered row. Measuring arenas only add up.
  void init(const Model& model, bool spectral_input, Arena& arena);

  // The first layer's input, its column count of values to fill.
  float* input() { return input_; }

  // Runs every layer on input(); returns the output layer's values (its real rows first).
  const float* run();

 private:
  PackedLayer layers_[blob::kMaxLayers];
  uint32_t count_ = 0;
  float* input_ = nullptr;
  float* ping_ = nullptr;
  float* pong_ = nullptr;
};

}  // namespace flipnet

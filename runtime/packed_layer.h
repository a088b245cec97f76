// A dense layer with its weights repacked at init, in the policy's arena, into the panel layout
// of the chosen kernel set (runtime/kernels/panel_matrix_vector_kernel.h), so the step streams
// them sequentially and needs no horizontal sums. It costs a second copy of the weights
// (docs/runtime.md); the blob's own row-major weights stay what the model and the Jacobian read.
#pragma once

#include <cstddef>
#include <cstdint>

#include "runtime/arena.h"
#include "runtime/blob_format.h"
#include "runtime/kernels/kernel_set.h"

namespace flipnet {

class PackedLayer {
 public:
  // Carves room for a rows x cols layer (zeroed) from `arena`; when it measures, only sizes.
  void init(uint32_t rows, uint32_t cols, blob::Activation activation,
            const kernels::KernelSet& kernels, Arena& arena);
  // Writes row r (cols values) and its bias.
  void set_row(uint32_t r, const float* values, float bias);

  // out (padded_rows values) = act(W in + b), `in` of cols values. Padding rows come out as
  // act(0); the next layer has no columns for them.
  void forward(const float* in, float* out) const;

  uint32_t rows() const { return rows_; }
  uint32_t cols() const { return cols_; }
  uint32_t padded_rows() const { return padded_rows_; }

 private:
  float* panels_ = nullptr;
  float* bias_ = nullptr;
  uint32_t rows_ = 0, cols_ = 0, padded_rows_ = 0, lanes_ = 1, group_ = 1;
  blob::Activation activation_ = blob::Activation::kIdentity;
  const kernels::KernelSet* kernels_ = nullptr;
};

}  // namespace flipnet

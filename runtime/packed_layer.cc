#include "runtime/packed_layer.h"

#include "runtime/activation.h"

namespace flipnet {

void PackedLayer::init(uint32_t rows, uint32_t cols, blob::Activation activation,
                       const kernels::KernelSet& kernels, Arena& arena) {
  rows_ = rows;
  cols_ = cols;
  chunk_ = kernels.lanes;
  padded_rows_ = (rows + 3) / 4 * 4;
  padded_cols_ = (cols + 2 * chunk_ - 1) / (2 * chunk_) * (2 * chunk_);
  activation_ = activation;
  kernels_ = &kernels;
  const size_t count = size_t{padded_rows_} * padded_cols_;
  panels_ = arena.allocate<float>(count);
  bias_ = arena.allocate<float>(padded_rows_);
  if (panels_ == nullptr || bias_ == nullptr) return;  // measuring, or the caller sees overflow
  for (size_t i = 0; i < count; ++i) panels_[i] = 0.0f;
  for (uint32_t r = 0; r < padded_rows_; ++r) bias_[r] = 0.0f;
}

void PackedLayer::set_row(uint32_t r, const float* values, float bias) {
  if (panels_ == nullptr || r >= rows_) return;
  // Block of four rows, then column chunk pairs of 2 * chunk, inside each pair the four rows'
  // first chunk and then their second: see panel_matrix_vector_kernel.h.
  float* block = panels_ + size_t{r / 4 * 4} * padded_cols_;
  const uint32_t row_in_block = r % 4;
  for (uint32_t c = 0; c < cols_; ++c) {
    const uint32_t pair = c / (2 * chunk_);
    const uint32_t half = (c / chunk_) % 2;
    const uint32_t lane = c % chunk_;
    block[size_t{pair} * 8 * chunk_ + (half * 4 + row_in_block) * chunk_ + lane] = values[c];
  }
  bias_[r] = bias;
}

void PackedLayer::forward(const float* in, float* out) const {
  kernels_->panel_matrix_vector(panels_, bias_, padded_rows_, padded_cols_, in, out);
  if (activation_ == blob::Activation::kGelu) {
    kernels_->gelu(out, padded_rows_);  // vectorized; apply_activation's is the scalar reference
  } else {
    apply_activation(activation_, out, padded_rows_);
  }
}

}  // namespace flipnet

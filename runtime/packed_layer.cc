#include "runtime/packed_layer.h"

#include <cstdint>

#include "runtime/activation.h"

namespace flipnet {
namespace {
constexpr size_t kCacheLine = 64;
}  // namespace

void PackedLayer::init(uint32_t rows, uint32_t cols, blob::Activation activation,
                       const kernels::KernelSet& kernels, Arena& arena) {
  rows_ = rows;
  cols_ = cols;
  lanes_ = kernels.lanes;
  group_ = kernels.panel_group;
  padded_rows_ = (rows + lanes_ - 1) / lanes_ * lanes_;
  activation_ = activation;
  kernels_ = &kernels;
  const size_t count = size_t{padded_rows_} * cols_;
  // Cache-line aligned, so no vector load of a panel straddles two lines: stepped from `raw` in
  // whole floats (the arena aligns to 16) rather than cast from an integer, keeping provenance.
  float* raw = arena.allocate<float>(count + kCacheLine / sizeof(float));
  const size_t past_line = reinterpret_cast<uintptr_t>(raw) % kCacheLine;
  panels_ = raw == nullptr || past_line == 0 ? raw : raw + (kCacheLine - past_line) / sizeof(float);
  bias_ = arena.allocate<float>(padded_rows_);
  if (panels_ == nullptr || bias_ == nullptr) return;  // measuring, or the caller sees overflow
  for (size_t i = 0; i < count; ++i) panels_[i] = 0.0f;
  for (uint32_t r = 0; r < padded_rows_; ++r) bias_[r] = 0.0f;
}

void PackedLayer::set_row(uint32_t r, const float* values, float bias) {
  if (panels_ == nullptr || r >= rows_) return;
  // Panel r / lanes, in the group of group_ panels that starts at `first`; inside the group,
  // column c holds each panel's lanes values in turn (panel_matrix_vector_kernel.h).
  const uint32_t panel_count = padded_rows_ / lanes_;
  const uint32_t panel = r / lanes_;
  const uint32_t first = panel / group_ * group_;
  const uint32_t group = panel_count - first < group_ ? panel_count - first : group_;
  float* base =
      panels_ + size_t{first} * lanes_ * cols_ + size_t{panel - first} * lanes_ + r % lanes_;
  for (uint32_t c = 0; c < cols_; ++c) base[size_t{c} * group * lanes_] = values[c];
  bias_[r] = bias;
}

void PackedLayer::forward(const float* in, float* out) const {
  kernels_->panel_matrix_vector(panels_, bias_, padded_rows_, cols_, in, out);
  if (activation_ == blob::Activation::kGelu) {
    kernels_->gelu(out, padded_rows_);  // vectorized; apply_activation's is the scalar reference
  } else {
    apply_activation(activation_, out, padded_rows_);
  }
}

}  // namespace flipnet

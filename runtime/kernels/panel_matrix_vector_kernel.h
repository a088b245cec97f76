// y = W x + b for W repacked into panels (runtime/packed_layer.h): for each block of four rows,
// for each pair of column chunks of kLanes, the four rows' first chunk then their second chunk.
// The step then reads the weights as one sequential stream, which the prefetchers keep up with
// (the row-major kernel reads four streams at once and is 25-50 % slower from L2). Rows and
// columns are zero-padded: rows to a multiple of 4, columns to a multiple of 2 * kLanes, and `x`
// must hold padded_cols values with zeros past the real ones. Include after simd_vector.h.
#pragma once

#include <cstddef>
#include <cstdint>

namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE {

inline void panel_matrix_vector(const float* panels, const float* bias, uint32_t padded_rows,
                                uint32_t padded_cols, const float* x, float* y) {
  const float* p = panels;
  for (uint32_t r = 0; r < padded_rows; r += 4) {
    FloatVector a0 = {}, a1 = {}, a2 = {}, a3 = {};
    FloatVector b0 = {}, b1 = {}, b2 = {}, b3 = {};
    for (uint32_t c = 0; c < padded_cols; c += 2 * kLanes, p += 8 * kLanes) {
      const FloatVector x0 = load(x + c);
      const FloatVector x1 = load(x + c + kLanes);
      a0 += load(p) * x0;
      a1 += load(p + kLanes) * x0;
      a2 += load(p + 2 * kLanes) * x0;
      a3 += load(p + 3 * kLanes) * x0;
      b0 += load(p + 4 * kLanes) * x1;
      b1 += load(p + 5 * kLanes) * x1;
      b2 += load(p + 6 * kLanes) * x1;
      b3 += load(p + 7 * kLanes) * x1;
    }
    y[r] = sum_lanes(a0 + b0) + bias[r];
    y[r + 1] = sum_lanes(a1 + b1) + bias[r + 1];
    y[r + 2] = sum_lanes(a2 + b2) + bias[r + 2];
    y[r + 3] = sum_lanes(a3 + b3) + bias[r + 3];
  }
}

}  // namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE

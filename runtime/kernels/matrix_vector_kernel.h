// y = W x + b for a row-major W (rows x cols, PyTorch's Linear.weight, used in place from the
// blob). Four rows at a time share each load of x, with two accumulators per row so the
// multiply-adds of consecutive chunks do not wait on each other; the row sums are finished in
// scalar code. Include after simd_vector.h.
#pragma once

#include <cstddef>
#include <cstdint>

namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE {

// Dot products of four consecutive rows with x; row_sums[i] = W[i] . x.
inline void four_row_dot(const float* w, uint32_t cols, const float* x, float* row_sums) {
  const float* w0 = w;
  const float* w1 = w0 + cols;
  const float* w2 = w1 + cols;
  const float* w3 = w2 + cols;
  FloatVector a0 = {}, a1 = {}, a2 = {}, a3 = {};
  FloatVector b0 = {}, b1 = {}, b2 = {}, b3 = {};
  uint32_t c = 0;
  for (; c + 2 * kLanes <= cols; c += 2 * kLanes) {
    const FloatVector x0 = load(x + c);
    const FloatVector x1 = load(x + c + kLanes);
    a0 += load(w0 + c) * x0;
    a1 += load(w1 + c) * x0;
    a2 += load(w2 + c) * x0;
    a3 += load(w3 + c) * x0;
    b0 += load(w0 + c + kLanes) * x1;
    b1 += load(w1 + c + kLanes) * x1;
    b2 += load(w2 + c + kLanes) * x1;
    b3 += load(w3 + c + kLanes) * x1;
  }
  for (; c + kLanes <= cols; c += kLanes) {
    const FloatVector x0 = load(x + c);
    a0 += load(w0 + c) * x0;
    a1 += load(w1 + c) * x0;
    a2 += load(w2 + c) * x0;
    a3 += load(w3 + c) * x0;
  }
  float s0 = sum_lanes(a0 + b0), s1 = sum_lanes(a1 + b1);
  float s2 = sum_lanes(a2 + b2), s3 = sum_lanes(a3 + b3);
  for (; c < cols; ++c) {
    s0 += w0[c] * x[c];
    s1 += w1[c] * x[c];
    s2 += w2[c] * x[c];
    s3 += w3[c] * x[c];
  }
  row_sums[0] = s0;
  row_sums[1] = s1;
  row_sums[2] = s2;
  row_sums[3] = s3;
}

inline float one_row_dot(const float* w, uint32_t cols, const float* x) {
  FloatVector a = {};
  uint32_t c = 0;
  for (; c + kLanes <= cols; c += kLanes) a += load(w + c) * load(x + c);
  float sum = sum_lanes(a);
  for (; c < cols; ++c) sum += w[c] * x[c];
  return sum;
}

inline void matrix_vector(const float* weight, const float* bias, uint32_t rows, uint32_t cols,
                          const float* x, float* y) {
  uint32_t r = 0;
  for (; r + 4 <= rows; r += 4) {
    four_row_dot(weight + size_t{r} * cols, cols, x, y + r);
    for (uint32_t i = r; i < r + 4; ++i) y[i] += bias[i];
  }
  for (; r < rows; ++r) y[r] = one_row_dot(weight + size_t{r} * cols, cols, x) + bias[r];
}

}  // namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE

// sum += a * g for complex vectors kept split (real parts, imaginary parts): the 2-D filter's
// multiply-add of one window row's spectrum with its kernel row. Include after simd_vector.h.
#pragma once

#include <cstdint>

namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE {

inline void complex_multiply_add(const float* a_re, const float* a_im, const float* g_re,
                                 const float* g_im, uint32_t count, float* sum_re, float* sum_im) {
  uint32_t i = 0;
  for (; i + kLanes <= count; i += kLanes) {
    const FloatVector ar = load(a_re + i), ai = load(a_im + i);
    const FloatVector gr = load(g_re + i), gi = load(g_im + i);
    store(sum_re + i, load(sum_re + i) + (ar * gr - ai * gi));
    store(sum_im + i, load(sum_im + i) + (ar * gi + ai * gr));
  }
  for (; i < count; ++i) {
    sum_re[i] += a_re[i] * g_re[i] - a_im[i] * g_im[i];
    sum_im[i] += a_re[i] * g_im[i] + a_im[i] * g_re[i];
  }
}

}  // namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE

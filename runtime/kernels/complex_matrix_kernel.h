// C = A B for complex matrices kept split (real parts, imaginary parts), row-major: the small
// DFT matrices of the factored FFT (runtime/real_fft_factored.cc). Vectorized along C's rows,
// whose length must be a multiple of kLanes (the FFT pads them to 16). Include after
// simd_vector.h.
#pragma once

#include <cstddef>
#include <cstdint>

namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE {

inline void complex_matrix_multiply(const float* a_re, const float* a_im, uint32_t rows,
                                    uint32_t inner, const float* b_re, const float* b_im,
                                    uint32_t cols, float* c_re, float* c_im) {
  for (uint32_t r = 0; r < rows; ++r) {
    for (uint32_t c = 0; c < cols; c += kLanes) {
      FloatVector re = {}, im = {};
      for (uint32_t i = 0; i < inner; ++i) {
        const FloatVector ar = splat(a_re[size_t{r} * inner + i]);
        const FloatVector ai = splat(a_im[size_t{r} * inner + i]);
        const FloatVector br = load(b_re + size_t{i} * cols + c);
        const FloatVector bi = load(b_im + size_t{i} * cols + c);
        re += ar * br - ai * bi;
        im += ar * bi + ai * br;
      }
      store(c_re + size_t{r} * cols + c, re);
      store(c_im + size_t{r} * cols + c, im);
    }
  }
}

}  // namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE

// The direct-DFT-matrix path of RealFft (Algorithm::kDirect): forward and inverse on the
// cosine / sine table that init() in real_fft.cc builds. Split out so every algorithm reads on
// its own; the method is described in real_fft.cc's overview.
#include "runtime/real_fft.h"

#include <cstddef>
#include <cstdint>

#include "runtime/real_fft_internal.h"

namespace flipnet {

using real_fft_internal::direct_stride;

namespace {

// acc[k] += scale * row[k] for k < stride (a multiple of 4). Written in blocks of four so that
// -O2 (GCC's SLP vectorizer) turns each block into one SIMD multiply-add where there is SIMD.
void accumulate(float* __restrict acc, const float* __restrict row, float scale, size_t stride) {
  for (size_t k = 0; k < stride; k += 4) {
    acc[k] += scale * row[k];
    acc[k + 1] += scale * row[k + 1];
    acc[k + 2] += scale * row[k + 2];
    acc[k + 3] += scale * row[k + 3];
  }
}

}  // namespace

void RealFft::forward_direct(const float* in, ComplexFloat* out) {
  const uint32_t n = n_;
  const uint32_t h = n / 2;
  const uint32_t pairs = (n + 1) / 2 - 1;
  const size_t stride = direct_stride(n);
  float* re = accumulators_;
  float* im = accumulators_ + stride;
  for (size_t k = 0; k < stride; ++k) {
    re[k] = in[0];
    im[k] = 0;
  }
  if (n % 2 == 0) {
    for (size_t k = 0; k <= h; k += 2) re[k] += in[h];
    for (size_t k = 1; k <= h; k += 2) re[k] -= in[h];
  }
  const float* cosines = table_;
  const float* sines = table_ + pairs * stride;
  for (uint32_t j = 1; j <= pairs; ++j) {
    accumulate(re, cosines + (j - 1) * stride, in[j] + in[n - j], stride);
    accumulate(im, sines + (j - 1) * stride, in[n - j] - in[j], stride);
  }
  for (size_t k = 0; k <= h; ++k) out[k] = ComplexFloat{re[k], im[k]};
}

void RealFft::inverse_direct(const ComplexFloat* in, float* out) {
  const uint32_t n = n_;
  const uint32_t h = n / 2;
  const uint32_t pairs = (n + 1) / 2 - 1;
  const size_t stride = direct_stride(n);
  // a[j] = even part (cosines), b[j] = minus the odd part (sines): out[j] = a[j] - b[j],
  // out[n-j] = a[j] + b[j].
  float* a = accumulators_;
  float* b = accumulators_ + stride;
  for (size_t j = 0; j < stride; ++j) {
    a[j] = in[0].re;
    b[j] = 0;
  }
  if (n % 2 == 0) {
    for (size_t j = 0; j <= h; j += 2) a[j] += in[h].re;
    for (size_t j = 1; j <= h; j += 2) a[j] -= in[h].re;
  }
  const float* cosines = table_;
  const float* sines = table_ + pairs * stride;
  for (uint32_t k = 1; k <= pairs; ++k) {  // the matrix is symmetric in j and k
    accumulate(a, cosines + (k - 1) * stride, 2 * in[k].re, stride);
    accumulate(b, sines + (k - 1) * stride, 2 * in[k].im, stride);
  }
  out[0] = a[0];
  for (uint32_t j = 1; j <= pairs; ++j) {
    out[j] = a[j] - b[j];
    out[n - j] = a[j] + b[j];
  }
  if (n % 2 == 0) out[h] = a[h];
}

}  // namespace flipnet

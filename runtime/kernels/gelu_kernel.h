// GELU, exact erf form (PyTorch's default), vectorized. erf has no vector version in libm, and
// the tanh approximation of GELU is off by up to 5e-4, far outside the golden tolerance, so erf is
// evaluated here in two pieces whose coefficients were fitted for this file (Chebyshev
// interpolation, docs/performance.md "GELU"):
//   |x| < 1:      erf(x) = x P(x^2)                       P of degree 6
//   1 <= |x| <= 4: erf(x) = 1 - exp(-x^2) Q(|x| - 2.5)    Q of degree 10, erfc(x) e^{x^2} on [1, 4]
// |x| > 4 is clamped to 4, where erf is 1 in float. Measured against glibc's erf in double:
// at most 1.4e-7 absolute error for erf, 1.6e-7 relative for GELU (tests/runtime).
// Include after simd_vector.h.
#pragma once

#include <cstdint>

namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE {

template <int N>
inline FloatVector polynomial(const float (&coefficients)[N], FloatVector t) {
  FloatVector r = splat(coefficients[N - 1]);
  for (int i = N - 2; i >= 0; --i) r = r * t + coefficients[i];
  return r;
}

// e^x for x in [-88, 0]: x = n ln2 + r with |r| <= ln2/2, e^r by its degree-6 Taylor polynomial
// (error below 1 ulp there), 2^n built in the exponent bits.
inline FloatVector exp_nonpositive(FloatVector x) {
  constexpr float kLog2e = 1.44269504088896341f;
  constexpr float kLn2High = 0.693359375f;  // ln2 split so n * kLn2High is exact
  constexpr float kLn2Low = -2.12194440e-4f;
  constexpr float kTaylor[7] = {1.0f, 1.0f, 0.5f, 1.0f / 6, 1.0f / 24, 1.0f / 120, 1.0f / 720};
  // Truncation toward zero of t - 0.5 rounds t <= 0 to the nearest integer.
  const IntVector n = __builtin_convertvector(x * kLog2e - 0.5f, IntVector);
  const FloatVector nf = __builtin_convertvector(n, FloatVector);
  const FloatVector r = (x - nf * kLn2High) - nf * kLn2Low;
  const IntVector two_to_n = (n + 127) << 23;
  return polynomial(kTaylor, r) * as_float(two_to_n);
}

inline FloatVector erf_vector(FloatVector x) {
  constexpr float kSmall[7] = {1.1283791065216064f,   -0.3761262595653534f,  0.11283594369888306f,
                               -0.02685421146452427f, 0.005189087241888046f, -0.000801686430349946f,
                               7.875875598983839e-05f};
  constexpr float kLarge[11] = {
      0.21080636978149414f,    -0.0743475928902626f,    0.024938056245446205f,
      -0.007999388501048088f,  0.0024665086530148983f,  -0.0007389278616756201f,
      0.00021231356367934495f, -5.362729280022904e-05f, 1.4689557247038465e-05f,
      -6.377862064255169e-06f, 1.6118907524287351e-06f};
  const IntVector sign = as_int(x) & static_cast<int32_t>(0x80000000u);
  FloatVector a = as_float(as_int(x) & 0x7fffffff);
  a = a < 4.0f ? a : splat(4.0f);  // also maps NaN to 4: GELU's factor x keeps the NaN
  const FloatVector t = a * a;
  const FloatVector small = a * polynomial(kSmall, t);
  const FloatVector large = 1.0f - exp_nonpositive(-t) * polynomial(kLarge, a - 2.5f);
  const FloatVector magnitude = a < 1.0f ? small : large;
  return as_float(as_int(magnitude) | sign);
}

inline FloatVector gelu_vector(FloatVector x) {
  constexpr float kInvSqrt2 = 0.70710678118654752f;
  return 0.5f * x * (1.0f + erf_vector(x * kInvSqrt2));
}

inline void gelu(float* values, uint32_t count) {
  uint32_t i = 0;
  for (; i + kLanes <= count; i += kLanes) store(values + i, gelu_vector(load(values + i)));
  if (i < count) {
    const uint32_t rest = count - i;
    store_partial(values + i, gelu_vector(load_partial(values + i, rest)), rest);
  }
}

}  // namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE

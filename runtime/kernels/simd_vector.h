// The vector type the kernels are written in: GCC/Clang vector extensions, so one source becomes
// SSE2, AVX2 or NEON code by the flags of the file that includes it. Each kernels file defines
// FLIPNET_KERNEL_NAMESPACE and FLIPNET_KERNEL_LANES first; every inline function lands in that
// namespace, so two instruction sets never meet in one inline symbol (no ODR clash).
#pragma once

#include <cstdint>
#include <cstring>

#if !defined(FLIPNET_KERNEL_NAMESPACE) || !defined(FLIPNET_KERNEL_LANES)
#error "define FLIPNET_KERNEL_NAMESPACE and FLIPNET_KERNEL_LANES before including simd_vector.h"
#endif

namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE {

constexpr uint32_t kLanes = FLIPNET_KERNEL_LANES;
typedef float FloatVector __attribute__((vector_size(kLanes * sizeof(float))));
typedef int32_t IntVector __attribute__((vector_size(kLanes * sizeof(int32_t))));

// memcpy compiles to one unaligned vector load/store: the blob's weights are only 16-aligned.
inline FloatVector load(const float* p) {
  FloatVector v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(float* p, FloatVector v) {
  std::memcpy(p, &v, sizeof v);
}
// The first `count` (< kLanes) values, the rest zero.
inline FloatVector load_partial(const float* p, uint32_t count) {
  FloatVector v = {};
  for (uint32_t i = 0; i < count; ++i) v[i] = p[i];
  return v;
}
inline void store_partial(float* p, FloatVector v, uint32_t count) {
  for (uint32_t i = 0; i < count; ++i) p[i] = v[i];
}
inline FloatVector splat(float x) {
  return FloatVector{} + x;
}
inline float sum_lanes(FloatVector v) {
  float sum = 0.0f;
  for (uint32_t i = 0; i < kLanes; ++i) sum += v[i];
  return sum;
}
// Same-size vector casts reinterpret the bits (GCC and Clang document it).
inline FloatVector as_float(IntVector v) {
  return (FloatVector)v;
}
inline IntVector as_int(FloatVector v) {
  return (IntVector)v;
}

}  // namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE

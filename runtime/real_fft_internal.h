// Internal to RealFft, not runtime API: the helpers that real_fft.cc, real_fft_direct.cc and
// real_fft_bluestein.cc share. Include it from those files only.
#pragma once

#include <kiss_fft.h>

#include <cstddef>
#include <cstdint>

#include "runtime/real_fft.h"

namespace flipnet {
namespace real_fft_internal {

static_assert(sizeof(ComplexFloat) == sizeof(kiss_fft_cpx), "KISS must use float");
static_assert(alignof(ComplexFloat) == alignof(kiss_fft_cpx), "KISS must use float");

inline kiss_fft_cpx* as_kiss(ComplexFloat* p) {
  return reinterpret_cast<kiss_fft_cpx*>(p);
}
inline const kiss_fft_cpx* as_kiss(const ComplexFloat* p) {
  return reinterpret_cast<const kiss_fft_cpx*>(p);
}

// Row length of the direct matrix: bins 0..n/2, padded to a multiple of 4 (see accumulate in
// real_fft_direct.cc).
inline size_t direct_stride(uint32_t n) {
  return (size_t{n / 2} + 1 + 3) / 4 * 4;
}

}  // namespace real_fft_internal
}  // namespace flipnet

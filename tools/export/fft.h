// Fast Fourier transforms in double for the exporter's reference policy and precomputations, of
// any length: mixed-radix Cooley-Tukey over prime factors up to kLargestRadix, Bluestein's chirp-z
// (on a power-of-two length) for a larger one. Written apart from the runtime's KISS FFT (float,
// other algorithms), so the reference stays an independent check of it. Twiddles come from
// twiddle() (dft.h), whose angles are reduced in integers: errors stay near 1e-16 * log2(n).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "tools/export/dft.h"

namespace flipnet::tools {

// out[k] = sum_j in[j] e^{sign 2 pi i j k / n}, unscaled (sign -1: forward, +1: inverse). One
// object keeps its twiddle tables, so transforms of one length reuse them.
class FourierTransform {
 public:
  explicit FourierTransform(int sign) : sign_(sign < 0 ? -1 : 1) {}
  std::vector<Complex> operator()(const std::vector<Complex>& in);

 private:
  void run(const Complex* in, size_t stride, size_t n, Complex* out);
  void direct(const Complex* in, size_t stride, size_t n, Complex* out);
  void bluestein(const Complex* in, size_t stride, size_t n, Complex* out);
  const std::vector<Complex>& table(size_t n);  // twiddle(k, n, sign), k = 0..n-1

  int sign_;
  std::map<size_t, std::vector<Complex>> tables_;
};

// numpy.fft.rfft, unscaled: n/2+1 bins.
std::vector<Complex> rfft(const std::vector<double>& in, FourierTransform& forward);
// n * numpy.fft.irfft(bins, n), as c2r_direct: the imaginary parts of bin 0 and (n even) bin n/2
// are ignored. `inverse` has sign +1.
std::vector<double> c2r(const std::vector<Complex>& bins, uint32_t n, FourierTransform& inverse);

}  // namespace flipnet::tools

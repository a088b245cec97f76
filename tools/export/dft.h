// Direct (O(n^2)) discrete Fourier transforms in double: the definitions, written for clarity, not
// speed. The exporter's transforms run on fft.h; these are what tests and microbench/ check it
// and the runtime against. Angles are reduced modulo n in integers before the sine/cosine, so
// large index products lose nothing.
#pragma once

#include <complex>
#include <cstdint>
#include <vector>

namespace flipnet::tools {

using Complex = std::complex<double>;

// e^{sign * 2 pi i k / n}
Complex twiddle(int64_t k, int64_t n, int sign);

// out[v] = sum_j in[j] e^{-2 pi i j v / n}, v = 0..n/2 (numpy.fft.rfft, unscaled).
std::vector<Complex> rfft_direct(const std::vector<double>& in);

// out[j] = Re X0 + 2 sum_{k=1}^{ceil(n/2)-1} Re(X_k e^{+2 pi i j k / n}) + [n even](-1)^j Re
// X_{n/2}, j = 0..n-1, from n/2+1 bins (n * numpy.fft.irfft: imaginary parts of bins 0 and n/2
// ignored).
std::vector<double> c2r_direct(const std::vector<Complex>& bins, uint32_t n);

}  // namespace flipnet::tools

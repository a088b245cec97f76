// Direct (O(n^2) per axis) discrete Fourier transforms in double, written for clarity, not
// speed: the exporter's reference and precomputation never run in a control loop. Angles are
// reduced modulo n in integers before the sine/cosine, so large index products lose nothing.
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

// 2-D, PyTorch's norm='ortho' convention, X row-major (rows x cols):
// rfft2 -> (rows, cols/2+1); irfft2 with s=(rows, cols): complex inverse along rows, then c2r
// along cols.
std::vector<Complex> rfft2_ortho(const std::vector<double>& x, uint32_t rows, uint32_t cols);
std::vector<double> irfft2_ortho(const std::vector<Complex>& y, uint32_t rows, uint32_t cols);

// 1-D along the rows (time) of a (rows x cols) matrix, norm='ortho':
// rfft -> (rows/2+1, cols); irfft with n=rows -> (rows, cols).
std::vector<Complex> rfft_rows_ortho(const std::vector<double>& x, uint32_t rows, uint32_t cols);
std::vector<double> irfft_rows_ortho(const std::vector<Complex>& y, uint32_t rows, uint32_t cols);

}  // namespace flipnet::tools

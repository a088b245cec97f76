// The inverse real FFT folded into the first dense layer: W irfft(s) = (W C) s, where C is
// RealFft::inverse of length n written as a matrix over the split spectrum
// s = (re 0 .. re b-1, im 0 .. im b-1), b = n/2 + 1 (SpectralWindow::filtered_spectrum). A spectral
// model's first layer then reads the filtered spectrum and the step does no inverse FFT at all
// (docs/performance.md). Init-time code.
#pragma once

#include <cstdint>

namespace flipnet {

// cos and sin of 2 pi m / n for m < n, in double.
void fill_unit_circle(uint32_t n, double* cosines, double* sines);

// out (2 * (n/2 + 1) values) = row r of W C, for `weight_row` = row r of W (n values).
// The columns of the imaginary parts of bin 0 and (n even) bin n/2 are exactly 0, as the
// inverse ignores them.
void fold_inverse_fft_row(const float* weight_row, uint32_t n, const double* cosines,
                          const double* sines, float* out);

}  // namespace flipnet

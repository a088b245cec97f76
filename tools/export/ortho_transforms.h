// The transforms of FlipNet's filter as PyTorch computes them with norm='ortho', in double on
// fft.h: O(n log n) per axis, so the reference's full window transform of obs_len 4096 costs
// milliseconds. X is row-major (rows x cols); tests check them against the direct sums of dft.h.
#pragma once

#include <cstdint>
#include <vector>

#include "tools/export/dft.h"

namespace flipnet::tools {

// 2-D: rfft2 -> (rows, cols/2+1); irfft2 with s=(rows, cols): complex inverse along rows, then c2r
// along cols.
std::vector<Complex> rfft2_ortho(const std::vector<double>& x, uint32_t rows, uint32_t cols);
std::vector<double> irfft2_ortho(const std::vector<Complex>& y, uint32_t rows, uint32_t cols);

// 1-D along the rows (time) of a (rows x cols) matrix: rfft -> (rows/2+1, cols); irfft with
// n=rows -> (rows, cols).
std::vector<Complex> rfft_rows_ortho(const std::vector<double>& x, uint32_t rows, uint32_t cols);
std::vector<double> irfft_rows_ortho(const std::vector<Complex>& y, uint32_t rows, uint32_t cols);

}  // namespace flipnet::tools

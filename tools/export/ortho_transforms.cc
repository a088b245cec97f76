#include "tools/export/ortho_transforms.h"

#include <cmath>

#include "tools/export/fft.h"

namespace flipnet::tools {
namespace {

// Column `c` of a row-major (rows x cols) matrix.
template <typename T>
std::vector<T> column(const std::vector<T>& m, uint32_t rows, uint32_t cols, uint32_t c) {
  std::vector<T> out(rows);
  for (uint32_t r = 0; r < rows; ++r) out[r] = m[size_t{r} * cols + c];
  return out;
}

template <typename T>
std::vector<T> row(const std::vector<T>& m, uint32_t cols, uint32_t r) {
  const auto begin = m.begin() + static_cast<long>(size_t{r} * cols);
  return std::vector<T>(begin, begin + cols);
}

}  // namespace

// The 2-D sum taken one axis at a time (the kernel e^{-2 pi i (l t / rows + v d / cols)} is a
// product): along each row first, then along the rows.
std::vector<Complex> rfft2_ortho(const std::vector<double>& x, uint32_t rows, uint32_t cols) {
  const uint32_t bins = cols / 2 + 1;
  const double scale = 1.0 / std::sqrt(static_cast<double>(rows) * cols);
  FourierTransform forward(-1);
  std::vector<Complex> per_row(size_t{rows} * bins);
  for (uint32_t t = 0; t < rows; ++t) {
    const std::vector<Complex> f = rfft(row(x, cols, t), forward);
    for (uint32_t v = 0; v < bins; ++v) per_row[size_t{t} * bins + v] = f[v];
  }
  std::vector<Complex> y(size_t{rows} * bins);
  for (uint32_t v = 0; v < bins; ++v) {
    const std::vector<Complex> f = forward(column(per_row, rows, bins, v));
    for (uint32_t l = 0; l < rows; ++l) y[size_t{l} * bins + v] = f[l] * scale;
  }
  return y;
}

std::vector<double> irfft2_ortho(const std::vector<Complex>& y, uint32_t rows, uint32_t cols) {
  const uint32_t bins = cols / 2 + 1;
  const double scale = 1.0 / std::sqrt(static_cast<double>(rows) * cols);
  FourierTransform inverse(+1);
  // Complex inverse along the rows first ...
  std::vector<Complex> a(size_t{rows} * bins);
  for (uint32_t v = 0; v < bins; ++v) {
    const std::vector<Complex> f = inverse(column(y, rows, bins, v));
    for (uint32_t s = 0; s < rows; ++s) a[size_t{s} * bins + v] = f[s];
  }
  // ... then c2r along the columns of each row.
  std::vector<double> x(size_t{rows} * cols);
  for (uint32_t s = 0; s < rows; ++s) {
    const std::vector<double> r = c2r(row(a, bins, s), cols, inverse);
    for (uint32_t d = 0; d < cols; ++d) x[size_t{s} * cols + d] = r[d] * scale;
  }
  return x;
}

std::vector<Complex> rfft_rows_ortho(const std::vector<double>& x, uint32_t rows, uint32_t cols) {
  const uint32_t bins = rows / 2 + 1;
  const double scale = 1.0 / std::sqrt(static_cast<double>(rows));
  FourierTransform forward(-1);
  std::vector<Complex> y(size_t{bins} * cols);
  for (uint32_t d = 0; d < cols; ++d) {
    const std::vector<Complex> f = rfft(column(x, rows, cols, d), forward);
    for (uint32_t k = 0; k < bins; ++k) y[size_t{k} * cols + d] = f[k] * scale;
  }
  return y;
}

std::vector<double> irfft_rows_ortho(const std::vector<Complex>& y, uint32_t rows, uint32_t cols) {
  const uint32_t bins = rows / 2 + 1;
  const double scale = 1.0 / std::sqrt(static_cast<double>(rows));
  FourierTransform inverse(+1);
  std::vector<double> x(size_t{rows} * cols);
  for (uint32_t d = 0; d < cols; ++d) {
    const std::vector<double> f = c2r(column(y, bins, cols, d), rows, inverse);
    for (uint32_t s = 0; s < rows; ++s) x[size_t{s} * cols + d] = f[s] * scale;
  }
  return x;
}

}  // namespace flipnet::tools

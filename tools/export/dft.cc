#include "tools/export/dft.h"

#include <cmath>

namespace flipnet::tools {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// twiddle(k, n, sign) for k = 0..n-1: the sums below index it with (k * j) mod n instead of
// calling cos and sin per term (the 2-D reference of a 348-wide observation made 17 million
// such calls per step).
std::vector<Complex> twiddle_table(uint32_t n, int sign) {
  std::vector<Complex> table(n);
  for (uint32_t k = 0; k < n; ++k) table[k] = twiddle(k, n, sign);
  return table;
}

const Complex& at(const std::vector<Complex>& table, uint64_t k, uint64_t j) {
  return table[(k * j) % table.size()];
}

// c2r of one column/row given as a strided view; `inverse` is twiddle_table(n, +1).
double c2r_at(const Complex* bins, size_t stride, uint32_t n, uint32_t j,
              const std::vector<Complex>& inverse) {
  double sum = bins[0].real();
  for (uint32_t k = 1; 2 * k < n; ++k) sum += 2.0 * (bins[k * stride] * at(inverse, k, j)).real();
  if (n % 2 == 0 && n > 0) sum += ((j % 2) ? -1.0 : 1.0) * bins[(n / 2) * stride].real();
  return sum;
}

}  // namespace

Complex twiddle(int64_t k, int64_t n, int sign) {
  const int64_t m = ((k % n) + n) % n;
  const double angle = kTwoPi * static_cast<double>(m) / static_cast<double>(n);
  return {std::cos(angle), sign * std::sin(angle)};
}

std::vector<Complex> rfft_direct(const std::vector<double>& in) {
  const auto n = static_cast<uint32_t>(in.size());
  const std::vector<Complex> forward = twiddle_table(n, -1);
  std::vector<Complex> out(n / 2 + 1);
  for (uint32_t v = 0; v <= n / 2; ++v) {
    for (uint32_t j = 0; j < n; ++j) out[v] += in[j] * at(forward, j, v);
  }
  return out;
}

std::vector<double> c2r_direct(const std::vector<Complex>& bins, uint32_t n) {
  const std::vector<Complex> inverse = twiddle_table(n, +1);
  std::vector<double> out(n);
  for (uint32_t j = 0; j < n; ++j) out[j] = c2r_at(bins.data(), 1, n, j, inverse);
  return out;
}

// The 2-D sum taken one axis at a time (the kernel e^{-2 pi i (l t / rows + v d / cols)} is a
// product): along each row first, then along the rows.
std::vector<Complex> rfft2_ortho(const std::vector<double>& x, uint32_t rows, uint32_t cols) {
  const uint32_t bins = cols / 2 + 1;
  const double scale = 1.0 / std::sqrt(static_cast<double>(rows) * cols);
  const std::vector<Complex> along_cols = twiddle_table(cols, -1);
  const std::vector<Complex> along_rows = twiddle_table(rows, -1);
  std::vector<Complex> per_row(size_t{rows} * bins);
  for (uint32_t t = 0; t < rows; ++t) {
    for (uint32_t v = 0; v < bins; ++v) {
      Complex sum;
      for (uint32_t d = 0; d < cols; ++d) sum += x[size_t{t} * cols + d] * at(along_cols, v, d);
      per_row[size_t{t} * bins + v] = sum;
    }
  }
  std::vector<Complex> y(size_t{rows} * bins);
  for (uint32_t l = 0; l < rows; ++l) {
    for (uint32_t v = 0; v < bins; ++v) {
      Complex sum;
      for (uint32_t t = 0; t < rows; ++t)
        sum += per_row[size_t{t} * bins + v] * at(along_rows, l, t);
      y[size_t{l} * bins + v] = sum * scale;
    }
  }
  return y;
}

std::vector<double> irfft2_ortho(const std::vector<Complex>& y, uint32_t rows, uint32_t cols) {
  const uint32_t bins = cols / 2 + 1;
  const double scale = 1.0 / std::sqrt(static_cast<double>(rows) * cols);
  const std::vector<Complex> along_rows = twiddle_table(rows, +1);
  const std::vector<Complex> along_cols = twiddle_table(cols, +1);
  // Complex inverse along the rows first ...
  std::vector<Complex> a(size_t{rows} * bins);
  for (uint32_t s = 0; s < rows; ++s) {
    for (uint32_t v = 0; v < bins; ++v) {
      Complex sum;
      for (uint32_t l = 0; l < rows; ++l) sum += y[size_t{l} * bins + v] * at(along_rows, l, s);
      a[size_t{s} * bins + v] = sum;
    }
  }
  // ... then c2r along the columns of each row.
  std::vector<double> x(size_t{rows} * cols);
  for (uint32_t s = 0; s < rows; ++s) {
    for (uint32_t d = 0; d < cols; ++d)
      x[size_t{s} * cols + d] = c2r_at(&a[size_t{s} * bins], 1, cols, d, along_cols) * scale;
  }
  return x;
}

std::vector<Complex> rfft_rows_ortho(const std::vector<double>& x, uint32_t rows, uint32_t cols) {
  const uint32_t bins = rows / 2 + 1;
  const double scale = 1.0 / std::sqrt(static_cast<double>(rows));
  const std::vector<Complex> forward = twiddle_table(rows, -1);
  std::vector<Complex> y(size_t{bins} * cols);
  for (uint32_t k = 0; k < bins; ++k) {
    for (uint32_t d = 0; d < cols; ++d) {
      Complex sum;
      for (uint32_t t = 0; t < rows; ++t) sum += x[size_t{t} * cols + d] * at(forward, k, t);
      y[size_t{k} * cols + d] = sum * scale;
    }
  }
  return y;
}

std::vector<double> irfft_rows_ortho(const std::vector<Complex>& y, uint32_t rows, uint32_t cols) {
  const double scale = 1.0 / std::sqrt(static_cast<double>(rows));
  const std::vector<Complex> inverse = twiddle_table(rows, +1);
  std::vector<double> x(size_t{rows} * cols);
  for (uint32_t s = 0; s < rows; ++s) {
    for (uint32_t d = 0; d < cols; ++d)
      x[size_t{s} * cols + d] = c2r_at(&y[d], cols, rows, s, inverse) * scale;
  }
  return x;
}

}  // namespace flipnet::tools

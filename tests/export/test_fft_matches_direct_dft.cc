// The exporter's double FFTs (fft.h, ortho_transforms.h, spectral_kernel.h) against the direct
// sums they replace, written out here as plain O(n^2) loops: every length 1-160 (primes through
// Bluestein, composites through the mixed radix), long primes and powers of two, the 2-D and
// 1-D ortho transforms on every window shape up to 12 x 12, and G and the taps from them.
#include <catch2/catch.hpp>

#include <cmath>

#include "tests/support/test_models.h"
#include "tools/export/dft.h"
#include "tools/export/fft.h"
#include "tools/export/ortho_transforms.h"
#include "tools/export/spectral_kernel.h"

namespace flipnet::tools {
namespace {

std::vector<Complex> direct_dft(const std::vector<Complex>& x, int sign) {
  const size_t n = x.size();
  std::vector<Complex> out(n);
  for (size_t k = 0; k < n; ++k) {
    for (size_t j = 0; j < n; ++j)
      out[k] += x[j] * twiddle(static_cast<int64_t>(j * k % n), static_cast<int64_t>(n), sign);
  }
  return out;
}

// max |a - b| / max(1, max |b|).
template <typename T>
double relative_error(const std::vector<T>& a, const std::vector<T>& b) {
  REQUIRE(a.size() == b.size());
  double worst = 0.0, norm = 1.0;
  for (size_t i = 0; i < a.size(); ++i) {
    worst = std::fmax(worst, std::abs(a[i] - b[i]));
    norm = std::fmax(norm, std::abs(b[i]));
  }
  return worst / norm;
}

std::vector<Complex> random_complex(size_t n, testing::Rng& rng) {
  std::vector<Complex> x(n);
  for (Complex& v : x) v = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
  return x;
}

std::vector<double> random_real(size_t n, testing::Rng& rng) {
  std::vector<double> x(n);
  for (double& v : x) v = rng.uniform(-2, 2);
  return x;
}

// The 2-D ortho transforms as direct sums along each axis.
std::vector<Complex> direct_rfft2_ortho(const std::vector<double>& x, uint32_t rows,
                                        uint32_t cols) {
  const uint32_t bins = cols / 2 + 1;
  const double scale = 1.0 / std::sqrt(static_cast<double>(rows) * cols);
  std::vector<Complex> y(size_t{rows} * bins);
  for (uint32_t l = 0; l < rows; ++l) {
    for (uint32_t v = 0; v < bins; ++v) {
      Complex sum;
      for (uint32_t t = 0; t < rows; ++t) {
        for (uint32_t d = 0; d < cols; ++d)
          sum += x[size_t{t} * cols + d] * twiddle(int64_t{l} * t, rows, -1) *
                 twiddle(int64_t{v} * d, cols, -1);
      }
      y[size_t{l} * bins + v] = sum * scale;
    }
  }
  return y;
}

std::vector<double> direct_irfft2_ortho(const std::vector<Complex>& y, uint32_t rows,
                                        uint32_t cols) {
  const uint32_t bins = cols / 2 + 1;
  const double scale = 1.0 / std::sqrt(static_cast<double>(rows) * cols);
  std::vector<double> x(size_t{rows} * cols);
  for (uint32_t s = 0; s < rows; ++s) {
    std::vector<Complex> a(bins);
    for (uint32_t v = 0; v < bins; ++v) {
      for (uint32_t l = 0; l < rows; ++l)
        a[v] += y[size_t{l} * bins + v] * twiddle(int64_t{l} * s, rows, +1);
    }
    const std::vector<double> r = c2r_direct(a, cols);
    for (uint32_t d = 0; d < cols; ++d) x[size_t{s} * cols + d] = r[d] * scale;
  }
  return x;
}

std::vector<Complex> direct_rfft_rows_ortho(const std::vector<double>& x, uint32_t rows,
                                            uint32_t cols) {
  const uint32_t bins = rows / 2 + 1;
  std::vector<Complex> y(size_t{bins} * cols);
  for (uint32_t d = 0; d < cols; ++d) {
    std::vector<double> column(rows);
    for (uint32_t t = 0; t < rows; ++t) column[t] = x[size_t{t} * cols + d];
    const std::vector<Complex> f = rfft_direct(column);
    for (uint32_t k = 0; k < bins; ++k)
      y[size_t{k} * cols + d] = f[k] / std::sqrt(static_cast<double>(rows));
  }
  return y;
}

std::vector<double> direct_irfft_rows_ortho(const std::vector<Complex>& y, uint32_t rows,
                                            uint32_t cols) {
  const uint32_t bins = rows / 2 + 1;
  std::vector<double> x(size_t{rows} * cols);
  for (uint32_t d = 0; d < cols; ++d) {
    std::vector<Complex> column(bins);
    for (uint32_t k = 0; k < bins; ++k) column[k] = y[size_t{k} * cols + d];
    const std::vector<double> f = c2r_direct(column, rows);
    for (uint32_t t = 0; t < rows; ++t)
      x[size_t{t} * cols + d] = f[t] / std::sqrt(static_cast<double>(rows));
  }
  return x;
}

TEST_CASE("the double FFT equals the direct DFT at every length 1-160, both signs") {
  testing::Rng rng(31);
  FourierTransform forward(-1), inverse(+1);
  for (size_t n = 1; n <= 160; ++n) {
    const std::vector<Complex> x = random_complex(n, rng);
    INFO("n = " << n);
    CHECK(relative_error(forward(x), direct_dft(x, -1)) < 1e-13);
    CHECK(relative_error(inverse(x), direct_dft(x, +1)) < 1e-13);
  }
}

TEST_CASE("the double FFT equals the direct DFT at long primes, prime products and powers of 2") {
  testing::Rng rng(32);
  FourierTransform forward(-1);
  for (size_t n : {251, 256, 289, 323, 1009, 1024, 2310, 4093, 4096}) {
    const std::vector<Complex> x = random_complex(n, rng);
    INFO("n = " << n);
    CHECK(relative_error(forward(x), direct_dft(x, -1)) < 1e-12);
  }
}

TEST_CASE("rfft and c2r equal rfft_direct and c2r_direct, the ignored imaginary parts too") {
  testing::Rng rng(33);
  FourierTransform forward(-1), inverse(+1);
  for (uint32_t n = 1; n <= 70; ++n) {
    const std::vector<double> x = random_real(n, rng);
    const std::vector<Complex> bins = random_complex(n / 2 + 1, rng);  // Im of 0, n/2 not zero
    INFO("n = " << n);
    CHECK(relative_error(rfft(x, forward), rfft_direct(x)) < 1e-13);
    CHECK(relative_error(c2r(bins, n, inverse), c2r_direct(bins, n)) < 1e-13);
  }
}

TEST_CASE("the 2-D and 1-D ortho transforms equal their direct sums on every shape up to 12x12") {
  testing::Rng rng(34);
  for (uint32_t rows = 1; rows <= 12; ++rows) {
    for (uint32_t cols = 1; cols <= 12; ++cols) {
      INFO("rows " << rows << ", cols " << cols);
      const std::vector<double> x = random_real(size_t{rows} * cols, rng);
      CHECK(relative_error(rfft2_ortho(x, rows, cols), direct_rfft2_ortho(x, rows, cols)) < 1e-13);
      CHECK(relative_error(rfft_rows_ortho(x, rows, cols), direct_rfft_rows_ortho(x, rows, cols)) <
            1e-13);
      const std::vector<Complex> y2 = random_complex(size_t{rows} * (cols / 2 + 1), rng);
      CHECK(relative_error(irfft2_ortho(y2, rows, cols), direct_irfft2_ortho(y2, rows, cols)) <
            1e-13);
      const std::vector<Complex> y1 = random_complex(size_t{rows / 2 + 1} * cols, rng);
      CHECK(relative_error(irfft_rows_ortho(y1, rows, cols),
                           direct_irfft_rows_ortho(y1, rows, cols)) < 1e-13);
    }
  }
}

TEST_CASE("G and the taps equal their defining sums, odd and even windows") {
  testing::Rng rng(35);
  for (const auto& [l, d] :
       {std::pair<uint32_t, uint32_t>{1, 1}, {2, 3}, {7, 5}, {16, 17}, {9, 4}}) {
    INFO("L " << l << ", D " << d);
    const uint32_t bins = d / 2 + 1;
    const std::vector<Complex> k2 = random_complex(size_t{l} * bins, rng);
    std::vector<Complex> g(size_t{l} * bins);
    for (uint32_t t = 0; t < l; ++t) {
      for (uint32_t v = 0; v < bins; ++v) {
        for (uint32_t u = 0; u < l; ++u)
          g[size_t{t} * bins + v] += k2[size_t{u} * bins + v] * twiddle(int64_t{u} * t, l, -1);
        g[size_t{t} * bins + v] /= static_cast<double>(l) * d;
      }
    }
    CHECK(relative_error(spectral_g(k2, l, d), g) < 1e-13);
    const std::vector<Complex> k1 = random_complex(size_t{l / 2 + 1} * d, rng);
    std::vector<double> taps(size_t{l} * d);
    for (uint32_t t = 0; t < l; ++t) {
      for (uint32_t c = 0; c < d; ++c) {
        double sum = k1[c].real();
        for (uint32_t k = 1; 2 * k < l; ++k)
          sum += 2.0 * (k1[size_t{k} * d + c] * twiddle(int64_t{k} * t, l, -1)).real();
        if (l % 2 == 0) sum += ((t % 2) ? -1.0 : 1.0) * k1[size_t{l / 2} * d + c].real();
        taps[size_t{t} * d + c] = sum / l;
      }
    }
    CHECK(relative_error(temporal_taps(k1, l, d), taps) < 1e-13);
  }
}

}  // namespace
}  // namespace flipnet::tools

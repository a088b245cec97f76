#include "tools/export/fft.h"

namespace flipnet::tools {
namespace {

// At or below this length the direct sum is as quick as any split.
constexpr size_t kDirectLength = 16;
// Prime factors up to this are split off (n * p work per split); a larger smallest factor goes
// to Bluestein, whose cost does not depend on the factors.
constexpr size_t kLargestRadix = 16;

size_t smallest_factor(size_t n) {
  for (size_t p = 2; p * p <= n; ++p) {
    if (n % p == 0) return p;
  }
  return n;
}

}  // namespace

const std::vector<Complex>& FourierTransform::table(size_t n) {
  std::vector<Complex>& t = tables_[n];
  if (t.size() != n) {
    t.resize(n);
    for (size_t k = 0; k < n; ++k)
      t[k] = twiddle(static_cast<int64_t>(k), static_cast<int64_t>(n), sign_);
  }
  return t;
}

std::vector<Complex> FourierTransform::operator()(const std::vector<Complex>& in) {
  std::vector<Complex> out(in.size());
  if (!in.empty()) run(in.data(), 1, in.size(), out.data());
  return out;
}

void FourierTransform::direct(const Complex* in, size_t stride, size_t n, Complex* out) {
  const std::vector<Complex>& w = table(n);
  for (size_t k = 0; k < n; ++k) {
    Complex sum;
    for (size_t j = 0; j < n; ++j) sum += in[j * stride] * w[(j * k) % n];
    out[k] = sum;
  }
}

// Decimation in time: the p sub-sequences in[r + p j] each transformed at length m = n / p, then
// X[k + q m] = sum_r w_n^{r (k + q m)} S_r[k].
void FourierTransform::run(const Complex* in, size_t stride, size_t n, Complex* out) {
  if (n <= kDirectLength) return direct(in, stride, n, out);
  const size_t p = smallest_factor(n);
  if (p > kLargestRadix) return bluestein(in, stride, n, out);
  const size_t m = n / p;
  std::vector<Complex> sub(n);
  for (size_t r = 0; r < p; ++r) run(in + r * stride, stride * p, m, sub.data() + r * m);
  const std::vector<Complex>& w = table(n);
  for (size_t q = 0; q < p; ++q) {
    for (size_t k = 0; k < m; ++k) {
      const size_t index = k + q * m;
      Complex sum = sub[k];
      for (size_t r = 1; r < p; ++r) sum += sub[r * m + k] * w[(r * index) % n];
      out[index] = sum;
    }
  }
}

// j k = (j^2 + k^2 - (k - j)^2) / 2, so X[k] = c_k sum_j (x_j c_j) conj(c_{k-j}) with the chirp
// c_j = e^{sign pi i j^2 / n}: a circular convolution of length M >= 2n - 1, a power of two.
void FourierTransform::bluestein(const Complex* in, size_t stride, size_t n, Complex* out) {
  size_t m = 1;
  while (m < 2 * n - 1) m *= 2;
  std::vector<Complex> chirp(n);
  const auto twice_n = static_cast<int64_t>(2 * n);
  for (size_t j = 0; j < n; ++j) {
    const auto square = static_cast<int64_t>((uint64_t{j} * j) % (2 * n));
    chirp[j] = twiddle(square, twice_n, sign_);
  }
  std::vector<Complex> a(m), b(m);
  for (size_t j = 0; j < n; ++j) a[j] = in[j * stride] * chirp[j];
  b[0] = std::conj(chirp[0]);
  for (size_t j = 1; j < n; ++j) b[j] = b[m - j] = std::conj(chirp[j]);
  FourierTransform forward(-1), inverse(+1);
  const std::vector<Complex> fa = forward(a), fb = forward(b);
  for (size_t i = 0; i < m; ++i) a[i] = fa[i] * fb[i];
  const std::vector<Complex> convolution = inverse(a);
  const double scale = 1.0 / static_cast<double>(m);
  for (size_t k = 0; k < n; ++k) out[k] = chirp[k] * convolution[k] * scale;
}

std::vector<Complex> rfft(const std::vector<double>& in, FourierTransform& forward) {
  const std::vector<Complex> full = forward(std::vector<Complex>(in.begin(), in.end()));
  return std::vector<Complex>(full.begin(), full.begin() + static_cast<long>(in.size() / 2 + 1));
}

// The Hermitian spectrum the bins stand for, then its inverse: Re X0 + 2 sum Re(X_k w^{jk}) (+
// the Nyquist term) is the real part of the full inverse.
std::vector<double> c2r(const std::vector<Complex>& bins, uint32_t n, FourierTransform& inverse) {
  std::vector<Complex> full(n);
  if (n == 0) return {};
  full[0] = bins[0].real();
  for (uint32_t k = 1; 2 * k < n; ++k) {
    full[k] = bins[k];
    full[n - k] = std::conj(bins[k]);
  }
  if (n % 2 == 0) full[n / 2] = bins[n / 2].real();
  const std::vector<Complex> x = inverse(full);
  std::vector<double> out(n);
  for (uint32_t j = 0; j < n; ++j) out[j] = x[j].real();
  return out;
}

}  // namespace flipnet::tools

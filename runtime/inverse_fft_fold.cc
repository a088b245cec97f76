#include "runtime/inverse_fft_fold.h"

#include <cmath>

namespace flipnet {

void fill_unit_circle(uint32_t n, double* cosines, double* sines) {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  for (uint32_t m = 0; m < n; ++m) {
    cosines[m] = std::cos(kTwoPi * m / n);
    sines[m] = std::sin(kTwoPi * m / n);
  }
}

void fold_inverse_fft_row(const float* weight_row, uint32_t n, const double* cosines,
                          const double* sines, float* out) {
  // RealFft::inverse: out[j] = Re X0 + 2 sum_{0<k<n/2} Re(X_k e^{+2 pi i jk/n}) + [n even]
  // (-1)^j Re X_{n/2}, and Re(X e^{i t}) = re cos t - im sin t.
  const uint32_t bins = n / 2 + 1;
  for (uint32_t k = 0; k < bins; ++k) {
    const bool edge = k == 0 || (n % 2 == 0 && k == n / 2);
    double re = 0.0, im = 0.0;
    uint32_t m = 0;  // j k mod n
    for (uint32_t j = 0; j < n; ++j) {
      re += double{weight_row[j]} * cosines[m];
      im -= double{weight_row[j]} * sines[m];
      m += k;
      if (m >= n) m -= n;
    }
    const double factor = edge ? 1.0 : 2.0;
    out[k] = static_cast<float>(factor * re);
    out[bins + k] = edge ? 0.0f : static_cast<float>(factor * im);
  }
}

}  // namespace flipnet

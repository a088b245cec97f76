// Bluestein's chirp-z paths of RealFft (kBluesteinReal, kBluesteinHalf): the per-call
// transforms on the chirp, kernel and twiddles that init() in real_fft.cc builds. Split out so
// every algorithm reads on its own; the derivation is in real_fft.cc's overview.
#include "runtime/real_fft.h"

#include <kiss_fft.h>

#include <cstddef>
#include <cstdint>

#include "runtime/real_fft_internal.h"

namespace flipnet {

using real_fft_internal::as_kiss;

// work_b = conj(work_a (*) K), the length-M cyclic convolution with the chirp kernel K: kernel_
// holds FFT(K) / M and IFFT(Y) = conj(FFT(conj Y)), so work_b = FFT(conj(FFT(work_a) kernel_)).
// `mirrored_kernel` convolves with K[-l] instead, whose FFT is kernel_ read at -f. Overwrites
// work_a.
void RealFft::bluestein_convolve(bool mirrored_kernel) {
  auto* const plan = static_cast<kiss_fft_cfg>(forward_plan_);
  kiss_fft(plan, as_kiss(work_a_), as_kiss(work_b_));
  const uint32_t size = fft_size_;
  ComplexFloat* a = work_a_;
  const ComplexFloat* b = work_b_;
  const ComplexFloat* k = kernel_;
  if (!mirrored_kernel) {
    for (uint32_t f = 0; f < size; ++f) {
      a[f] = ComplexFloat{b[f].re * k[f].re - b[f].im * k[f].im,
                          -(b[f].re * k[f].im + b[f].im * k[f].re)};
    }
  } else {
    a[0] = ComplexFloat{b[0].re * k[0].re - b[0].im * k[0].im,
                        -(b[0].re * k[0].im + b[0].im * k[0].re)};
    for (uint32_t f = 1; f < size; ++f) {
      const ComplexFloat kf = k[size - f];
      a[f] = ComplexFloat{b[f].re * kf.re - b[f].im * kf.im, -(b[f].re * kf.im + b[f].im * kf.re)};
    }
  }
  kiss_fft(plan, as_kiss(work_a_), as_kiss(work_b_));
}

void RealFft::forward_bluestein_real(const float* in, ComplexFloat* out) {
  const uint32_t n = n_;
  const uint32_t size = fft_size_;
  const ComplexFloat* c = chirp_;
  ComplexFloat* a = work_a_;
  for (uint32_t j = 0; j < n; ++j) a[j] = ComplexFloat{in[j] * c[j].re, -in[j] * c[j].im};
  for (uint32_t j = n; j < size; ++j) a[j] = ComplexFloat{0, 0};
  bluestein_convolve(false);
  // X_k = conj(c_k) conj(work_b_k) = conj(c_k work_b_k).
  const ComplexFloat* b = work_b_;
  for (uint32_t k = 0; k <= n / 2; ++k) {
    out[k] = ComplexFloat{c[k].re * b[k].re - c[k].im * b[k].im,
                          -(c[k].re * b[k].im + c[k].im * b[k].re)};
  }
  out[0].im = 0;
  if (n % 2 == 0) out[n / 2].im = 0;
}

void RealFft::inverse_bluestein_real(const ComplexFloat* in, float* out) {
  // out_j = Re sum_{k=0}^{h} w_k X_k e^{+2 pi i jk/n} = Re sum_k (w_k conj X_k) e^{-2 pi i jk/n},
  // w = 1 for bins 0 and n/2 (real parts only) and 2 otherwise: inputs 0..h and outputs 0..n-1,
  // the mirror image of the forward lag range.
  const uint32_t n = n_;
  const uint32_t h = n / 2;
  const uint32_t pairs = (n + 1) / 2 - 1;
  const uint32_t size = fft_size_;
  const ComplexFloat* c = chirp_;
  ComplexFloat* a = work_a_;
  a[0] = ComplexFloat{in[0].re, 0};  // c_0 = 1
  for (uint32_t k = 1; k <= pairs; ++k) {
    // 2 conj(X_k) conj(c_k) = 2 conj(X_k c_k)
    a[k] = ComplexFloat{2 * (in[k].re * c[k].re - in[k].im * c[k].im),
                        -2 * (in[k].re * c[k].im + in[k].im * c[k].re)};
  }
  if (n % 2 == 0) a[h] = ComplexFloat{in[h].re * c[h].re, -in[h].re * c[h].im};
  for (uint32_t k = h + 1; k < size; ++k) a[k] = ComplexFloat{0, 0};
  bluestein_convolve(true);
  // Re(conj(c_j) conj(work_b_j)) = Re(c_j work_b_j).
  const ComplexFloat* b = work_b_;
  for (uint32_t j = 0; j < n; ++j) out[j] = c[j].re * b[j].re - c[j].im * b[j].im;
}

void RealFft::forward_bluestein_half(const float* in, ComplexFloat* out) {
  const uint32_t m = n_ / 2;
  const uint32_t size = fft_size_;
  const ComplexFloat* c = chirp_;
  ComplexFloat* a = work_a_;
  for (size_t j = 0; j < m; ++j) {
    const float zr = in[2 * j];
    const float zi = in[2 * j + 1];
    a[j] = ComplexFloat{zr * c[j].re + zi * c[j].im, zi * c[j].re - zr * c[j].im};  // z conj(c)
  }
  for (uint32_t j = m; j < size; ++j) a[j] = ComplexFloat{0, 0};
  bluestein_convolve(false);
  // Z_k = conj(c_k work_b_k); then X_k = E + T and X_{m-k} = conj(E - T) with
  // E = (Z_k + conj Z_{m-k}) / 2 and T = (-i e^{-2 pi i k / n} / 2) (Z_k - conj Z_{m-k}).
  const ComplexFloat* b = work_b_;
  const ComplexFloat* t = twiddles_;
  const float z0r = c[0].re * b[0].re - c[0].im * b[0].im;
  const float z0i = -(c[0].re * b[0].im + c[0].im * b[0].re);
  out[0] = ComplexFloat{z0r + z0i, 0};
  out[m] = ComplexFloat{z0r - z0i, 0};
  for (uint32_t k = 1; k <= m / 2; ++k) {
    const uint32_t q = m - k;
    const float zkr = c[k].re * b[k].re - c[k].im * b[k].im;
    const float zki = -(c[k].re * b[k].im + c[k].im * b[k].re);
    const float zqr = c[q].re * b[q].re - c[q].im * b[q].im;
    const float zqi = -(c[q].re * b[q].im + c[q].im * b[q].re);
    const float er = 0.5f * (zkr + zqr);
    const float ei = 0.5f * (zki - zqi);
    const float dr = zkr - zqr;
    const float di = zki + zqi;
    const float tr = t[k].re * dr - t[k].im * di;
    const float ti = t[k].re * di + t[k].im * dr;
    out[q] = ComplexFloat{er - tr, ti - ei};
    out[k] = ComplexFloat{er + tr, ei + ti};
  }
}

void RealFft::inverse_bluestein_half(const ComplexFloat* in, float* out) {
  // Z'_k = F1 + G, Z'_{m-k} = conj(F1 - G), F1 = X_k + conj X_{m-k}, G = i e^{+2 pi i k / n}
  // (X_k - conj X_{m-k}); then z = IFFT_m(Z') = conj(FFT_m(conj Z')) gives out = n x.
  const uint32_t m = n_ / 2;
  const uint32_t size = fft_size_;
  const ComplexFloat* c = chirp_;
  const ComplexFloat* t = twiddles_;
  ComplexFloat* a = work_a_;
  // Bluestein input conj(Z'_k) conj(c_k) = conj(Z'_k c_k); c_0 = 1 and Im X_0, Im X_m are unused.
  a[0] = ComplexFloat{in[0].re + in[m].re, -(in[0].re - in[m].re)};
  for (uint32_t k = 1; k <= m / 2; ++k) {
    const uint32_t q = m - k;
    const float f1r = in[k].re + in[q].re;
    const float f1i = in[k].im - in[q].im;
    const float f2r = in[k].re - in[q].re;
    const float f2i = in[k].im + in[q].im;
    // 2 conj(t_k) = i e^{+2 pi i k / n}
    const float gr = 2 * (t[k].re * f2r + t[k].im * f2i);
    const float gi = 2 * (t[k].re * f2i - t[k].im * f2r);
    const float zkr = f1r + gr;
    const float zki = f1i + gi;
    const float zqr = f1r - gr;
    const float zqi = gi - f1i;
    a[q] = ComplexFloat{zqr * c[q].re - zqi * c[q].im, -(zqr * c[q].im + zqi * c[q].re)};
    a[k] = ComplexFloat{zkr * c[k].re - zki * c[k].im, -(zkr * c[k].im + zki * c[k].re)};
  }
  for (uint32_t k = m; k < size; ++k) a[k] = ComplexFloat{0, 0};
  bluestein_convolve(false);
  // z_j = conj(conj(c_j) conj(work_b_j)) = c_j work_b_j = x_{2j} + i x_{2j+1} (times n).
  const ComplexFloat* b = work_b_;
  for (size_t j = 0; j < m; ++j) {
    out[2 * j] = c[j].re * b[j].re - c[j].im * b[j].im;
    out[2 * j + 1] = c[j].re * b[j].im + c[j].im * b[j].re;
  }
}

}  // namespace flipnet

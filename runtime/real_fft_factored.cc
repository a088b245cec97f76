// RealFft's kFactoredHalf path (see real_fft.cc for the algorithm list). The packed complex
// signal z_j = x_{2j} + i x_{2j+1} of length m = P Q is transformed by Cooley-Tukey with index
// maps j = Q j1 + j2 and k = k1 + P k2:
//   Z_{k1 + P k2} = sum_{j2} e^{-2 pi i j2 k2 / Q} e^{-2 pi i j2 k1 / m} sum_{j1} z_{Q j1 + j2}
//                   e^{-2 pi i j1 k1 / P},
// i.e. one (Q x P)(P x P) complex matrix product, a pointwise twiddle and one (Q x Q)(Q x P)
// product, all on the vector kernels; then the real-FFT split of real_fft_bluestein.cc's half
// path. Hand-written because KISS FFT's butterfly for a prime factor such as 29 allocates.
#include <cstddef>

#include "runtime/real_fft.h"

namespace flipnet {

void RealFft::factored_dft(const ComplexFloat* in, bool conjugate_input, ComplexFloat* out) {
  const uint32_t p = factor_p_, q = factor_q_, row = padded_p_;
  const size_t stage = size_t{q} * row;
  // Gather: A[j2][j1] = z_{Q j1 + j2} (Q x P, unpadded: read element by element).
  float* a_re = stage_a_;
  float* a_im = stage_a_ + stage;
  const float sign = conjugate_input ? -1.0f : 1.0f;
  for (uint32_t j2 = 0; j2 < q; ++j2) {
    for (uint32_t j1 = 0; j1 < p; ++j1) {
      a_re[j2 * p + j1] = in[q * j1 + j2].re;
      a_im[j2 * p + j1] = sign * in[q * j1 + j2].im;
    }
  }
  float* b_re = stage_b_;
  float* b_im = stage_b_ + stage;
  kernels_->complex_matrix_multiply(a_re, a_im, q, p, dft_p_, dft_p_ + size_t{p} * row, row, b_re,
                                    b_im);
  for (size_t i = 0; i < 2 * stage; ++i) stage_a_[i] = 0.0f;
  kernels_->complex_multiply_add(b_re, b_im, stage_twiddles_, stage_twiddles_ + stage,
                                 static_cast<uint32_t>(stage), a_re, a_im);
  kernels_->complex_matrix_multiply(dft_q_, dft_q_ + size_t{q} * q, q, q, a_re, a_im, row, b_re,
                                    b_im);
  for (uint32_t k2 = 0; k2 < q; ++k2) {
    for (uint32_t k1 = 0; k1 < p; ++k1) {
      out[k1 + p * k2] = ComplexFloat{b_re[k2 * row + k1], b_im[k2 * row + k1]};
    }
  }
}

void RealFft::forward_factored_half(const float* in, ComplexFloat* out) {
  const uint32_t m = n_ / 2;
  // The real input read as m complex values, x_{2j} + i x_{2j+1}.
  factored_dft(reinterpret_cast<const ComplexFloat*>(in), false, work_a_);
  // X_k = E + T and X_{m-k} = conj(E - T), E = (Z_k + conj Z_{m-k}) / 2,
  // T = (-i e^{-2 pi i k / n} / 2) (Z_k - conj Z_{m-k}); as forward_bluestein_half.
  const ComplexFloat* z = work_a_;
  const ComplexFloat* t = twiddles_;
  out[0] = ComplexFloat{z[0].re + z[0].im, 0};
  out[m] = ComplexFloat{z[0].re - z[0].im, 0};
  for (uint32_t k = 1; k <= m / 2; ++k) {
    const uint32_t r = m - k;
    const float er = 0.5f * (z[k].re + z[r].re);
    const float ei = 0.5f * (z[k].im - z[r].im);
    const float dr = z[k].re - z[r].re;
    const float di = z[k].im + z[r].im;
    const float tr = t[k].re * dr - t[k].im * di;
    const float ti = t[k].re * di + t[k].im * dr;
    out[r] = ComplexFloat{er - tr, ti - ei};
    out[k] = ComplexFloat{er + tr, ei + ti};
  }
}

void RealFft::inverse_factored_half(const ComplexFloat* in, float* out) {
  // Z'_k = F1 + G, Z'_{m-k} = conj(F1 - G), F1 = X_k + conj X_{m-k},
  // G = i e^{+2 pi i k / n} (X_k - conj X_{m-k}); then z = conj(DFT_m(conj Z')) = n x, as
  // inverse_bluestein_half. Im X_0 and Im X_m are unused.
  const uint32_t m = n_ / 2;
  const ComplexFloat* t = twiddles_;
  ComplexFloat* z = work_a_;
  z[0] = ComplexFloat{in[0].re + in[m].re, in[0].re - in[m].re};
  for (uint32_t k = 1; k <= m / 2; ++k) {
    const uint32_t r = m - k;
    const float f1r = in[k].re + in[r].re;
    const float f1i = in[k].im - in[r].im;
    const float f2r = in[k].re - in[r].re;
    const float f2i = in[k].im + in[r].im;
    const float gr = 2 * (t[k].re * f2r + t[k].im * f2i);  // 2 conj(t_k) = i e^{+2 pi i k / n}
    const float gi = 2 * (t[k].re * f2i - t[k].im * f2r);
    z[r] = ComplexFloat{f1r - gr, gi - f1i};
    z[k] = ComplexFloat{f1r + gr, f1i + gi};
  }
  // DFT of conj Z' into the same buffer would overlap: the gather copies it first, so in place
  // is safe (factored_dft reads `in` only before it writes `out`).
  factored_dft(z, true, z);
  for (size_t j = 0; j < m; ++j) {
    out[2 * j] = z[j].re;
    out[2 * j + 1] = -z[j].im;
  }
}

}  // namespace flipnet

// Real FFT of any length n >= 1 with no heap use after init: the forward transform (n/2+1 bins,
// unscaled, as numpy.fft.rfft) and its c2r inverse (unscaled, as n * numpy.fft.irfft).
// KISS FFT allocates inside a transform for prime factors other than 2, 3, 5 and for in-place
// calls, so lengths it cannot do allocation-free go through another path (see real_fft.cc).
#pragma once

#include <cstddef>
#include <cstdint>

#include "runtime/kernels/kernel_set.h"
#include "runtime/span.h"
#include "runtime/status.h"

namespace flipnet {

struct ComplexFloat {
  float re;
  float im;
};

// One object serves both directions. forward() and inverse() use scratch inside the plan memory,
// so one object must not be used from two threads at once; they keep no state between calls.
class RealFft {
 public:
  // Bytes of plan and scratch memory init() needs for length n (0 if n is unsupported).
  static size_t required_bytes(uint32_t n);

  // Builds the plan inside `memory` (aligned to 16, at least required_bytes(n)); allocates nothing.
  Status init(uint32_t n, MutableByteSpan memory);

  // out[k] = sum_j in[j] e^{-2 pi i j k / n}, k = 0..n/2. `in` and `out` must not overlap.
  // Im out[0] and (n even) Im out[n/2] are exactly 0.
  void forward(const float* in, ComplexFloat* out);

  // out[j] = Re X0 + 2 sum_{k=1}^{ceil(n/2)-1} Re(X_k e^{+2 pi i j k / n})
  //          + [n even] (-1)^j Re X_{n/2}:
  // the imaginary parts of bin 0 and (n even) bin n/2 are ignored. `in` is not modified.
  void inverse(const ComplexFloat* in, float* out);

  uint32_t length() const { return n_; }

 private:
  // How a length is computed; init() picks the cheapest valid one (see real_fft.cc).
  enum class Algorithm : uint8_t {
    kDirect,         // precomputed DFT matrix, small n
    kKissReal,       // kiss_fftr, n even with n/2 {2,3,5}-smooth
    kKissComplex,    // kiss_fft of length n, n odd and {2,3,5}-smooth
    kBluesteinReal,  // chirp-z on length n (any n >= 2; the one for odd n)
    kBluesteinHalf,  // chirp-z on the length-n/2 complex transform + real split (even n)
    kFactoredHalf,   // n/2 = P Q, Q its {2,3,5}-smooth part: P- and Q-point DFT matrices + split
  };
  static constexpr int kAlgorithmCount = 6;
  friend struct RealFftTestAccess;  // tests force each algorithm so all of them are covered

  static bool supports(Algorithm algorithm, uint32_t n);
  static Algorithm choose(uint32_t n);
  static size_t required_bytes(uint32_t n, Algorithm algorithm);
  Status init(uint32_t n, Algorithm algorithm, MutableByteSpan memory);

  void forward_direct(const float* in, ComplexFloat* out);
  void inverse_direct(const ComplexFloat* in, float* out);
  void forward_kiss_complex(const float* in, ComplexFloat* out);
  void inverse_kiss_complex(const ComplexFloat* in, float* out);
  void forward_bluestein_real(const float* in, ComplexFloat* out);
  void inverse_bluestein_real(const ComplexFloat* in, float* out);
  void forward_bluestein_half(const float* in, ComplexFloat* out);
  void inverse_bluestein_half(const ComplexFloat* in, float* out);
  void bluestein_convolve(bool mirrored_kernel);
  void forward_factored_half(const float* in, ComplexFloat* out);
  void inverse_factored_half(const ComplexFloat* in, float* out);
  void factored_dft(const ComplexFloat* in, bool conjugate_input, ComplexFloat* out);

  // Set by init; all pointers point into the caller's memory.
  uint32_t n_ = 0;  // 0 until init succeeds; forward/inverse then do nothing
  Algorithm algorithm_ = Algorithm::kDirect;
  // Complex FFT length: M for Bluestein, n for kKissComplex.
  uint32_t fft_size_ = 0;
  // KISS states: kiss_fftr_cfg (kKissReal, forward and inverse) or kiss_fft_cfg (forward only).
  void* forward_plan_ = nullptr;
  void* inverse_plan_ = nullptr;
  // kDirect: cosine rows, then sine rows, and two rows of sums (rows padded to 4 floats).
  const float* table_ = nullptr;
  float* accumulators_ = nullptr;
  // Bluestein: chirp e^{i pi l^2 / L} (l < L), FFT(kernel) / M, and for kBluesteinHalf the split
  // twiddles -i e^{-2 pi i k / n} / 2.
  const ComplexFloat* chirp_ = nullptr;
  const ComplexFloat* kernel_ = nullptr;
  const ComplexFloat* twiddles_ = nullptr;
  // Scratch of fft_size_ entries each (kKissComplex, Bluestein); work_a_ also kFactoredHalf's
  // complex spectrum (n/2 entries).
  ComplexFloat* work_a_ = nullptr;
  ComplexFloat* work_b_ = nullptr;
  // kFactoredHalf (real_fft_factored.cc): n/2 = P Q, matrices split (all real parts, then all
  // imaginary parts), their rows padded to a multiple of 16: the P-point DFT matrix (P x P'),
  // the Q-point one (Q x Q), the stage twiddles (Q x P'), and two Q x P' work matrices.
  uint32_t factor_p_ = 0;
  uint32_t factor_q_ = 0;
  uint32_t padded_p_ = 0;
  const float* dft_p_ = nullptr;
  const float* dft_q_ = nullptr;
  const float* stage_twiddles_ = nullptr;
  float* stage_a_ = nullptr;
  float* stage_b_ = nullptr;
  const kernels::KernelSet* kernels_ = nullptr;
};

}  // namespace flipnet

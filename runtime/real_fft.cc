// Real FFT without heap use after init.
//
// KISS FFT allocates inside a transform for any prime factor other than 2, 3, 5 (its generic
// butterfly mallocs a scratch row) and for in-place calls. So KISS is only called out-of-place on
// {2,3,5}-smooth lengths, and every other length goes through a precomputed DFT matrix (small n)
// or Bluestein's chirp-z transform. Bluestein is hand-written here because KISS FFT has no
// allocation-free path for those lengths; it runs on a smooth-length KISS FFT, with the chirp and
// its spectrum precomputed at init in the caller's memory.
//
// Algorithms (RealFft::Algorithm), with h = n/2 and J = ceil(n/2) - 1:
//  kDirect        X_k = x_0 + sum_{j=1}^{J} (x_j + x_{n-j}) cos + i (x_{n-j} - x_j) sin
//                 [+ (-1)^k x_h]: the j <-> n-j symmetry halves the matrix to J x (h+1).
//  kKissReal      kiss_fftr / kiss_fftri (n even, n/2 smooth, n/2 >= 2).
//  kKissComplex   kiss_fft of length n on the real signal (n odd and smooth).
//  kBluesteinReal chirp-z directly on the real length-n signal. Only bins 0..h are needed
//                 (forward) or only inputs 0..h are non-zero (inverse), so the convolution only
//                 spans lags [-(n-1), h] and M >= n + h suffices instead of 2n - 1.
//  kBluesteinHalf n even: chirp-z on the packed complex signal z_j = x_{2j} + i x_{2j+1} of
//                 length m = n/2 (M >= 2m - 1 = n - 1), then the usual real-FFT split.
//  kFactoredHalf  n even, m = n/2 = P Q with Q the {2,3,5}-smooth part of m and 7 <= P <= 128:
//                 the length-m complex DFT as Cooley-Tukey over P x Q, both stages as small DFT
//                 matrices on the vector kernels (real_fft_factored.cc), then the same split.
//                 E.g. n = 348: m = 174 = 29 x 6, where Bluestein needs two FFTs of 360.
// init() estimates the operation count of every valid algorithm and takes the cheapest (see
// estimated_cost). Bluestein's M is any {2,3,5}-smooth size >= the lag span, not only a power of
// two: KISS is allocation-free on those too and e.g. n = 349 needs M = 540 instead of 1024.
//
// Bluestein, with c_l = e^{i pi l^2 / L}: e^{-2 pi i j k / L} = conj(c_j) conj(c_k) c_{j-k}, so
// y_j = sum_k u_k e^{-2 pi i j k / L} = conj(c_j) (u conj(c) * c)_j, a linear convolution done
// as a length-M cyclic one. The inverse FFT of that convolution is computed as the forward FFT of
// the conjugate, so one KISS plan serves both FFTs and the conjugations fold into loops that run
// anyway.
//
// Files: this one picks the algorithm, builds the plan and runs the KISS paths;
// real_fft_direct.cc holds the direct matrix, real_fft_bluestein.cc the chirp-z paths,
// real_fft_factored.cc the factored one, and
// real_fft_internal.h the helpers they share.
#include "runtime/real_fft.h"

#include <kiss_fft.h>
#include <kiss_fftr.h>

#include <cmath>
#include <initializer_list>

#include "runtime/arena.h"
#include "runtime/real_fft_internal.h"

namespace flipnet {

using real_fft_internal::as_kiss;
using real_fft_internal::direct_stride;

namespace {

// Keeps every size_t and int computation far from overflow, also on 32-bit targets.
constexpr uint32_t kMaxLength = 1u << 20;
// The direct matrix takes about n^2 bytes; past this it is never the cheapest anyway.
constexpr uint32_t kMaxDirectLength = 2048;
constexpr double kTwoPi = 6.283185307179586476925286766559;
// kFactoredHalf: its P-point stage costs P^2 per row, so a large prime part is Bluestein's.
constexpr uint32_t kMaxFactoredPart = 128;
// Rows of the factored matrices are padded to this (the widest vector's lanes).
constexpr uint32_t kFactoredRowPadding = 16;

// e^{2 pi i num / den} in double, rounded to float; exact at multiples of a quarter turn so that
// sin(pi) etc. give exact zeros (the Nyquist and DC bins then come out exactly real).
ComplexFloat unit_root(uint64_t num, uint64_t den) {
  num %= den;
  if ((4 * num) % den == 0) {
    static constexpr ComplexFloat kQuarter[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    return kQuarter[4 * num / den];
  }
  const double angle = kTwoPi * static_cast<double>(num) / static_cast<double>(den);
  return ComplexFloat{static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle))};
}

// The largest {2,3,5}-smooth divisor of size.
uint32_t smooth_part(uint32_t size) {
  uint32_t part = 1;
  for (uint32_t p : {2u, 3u, 5u}) {
    while (size % p == 0) {
      size /= p;
      part *= p;
    }
  }
  return part;
}

uint32_t padded_row(uint32_t length) {
  return (length + kFactoredRowPadding - 1) / kFactoredRowPadding * kFactoredRowPadding;
}

bool is_smooth(uint32_t size) {
  if (size == 0) return false;
  while (size % 2 == 0) size /= 2;
  while (size % 3 == 0) size /= 3;
  while (size % 5 == 0) size /= 5;
  return size == 1;
}

// Estimated cost of one KISS complex FFT of a smooth `size`, in "flops": radices in the order
// kf_factor picks them (4s, then 2, 3, 5) with the real operations per point and stage counted
// in kf_bfly2/4/3/5 (5, 9.5, 9.3, 15), plus kf_work's recursion, about 29 flops per call and 63
// per transform. Against timings of the scalar Debian build on x86-64 this is within 22% for
// every smooth size up to 1100, at 0.10 ns per unit.
double kiss_fft_cost(uint32_t size) {
  double per_point = 0;
  double calls = 1;
  double span = 1;
  uint32_t rest = size;
  while (rest > 1) {
    const uint32_t p = rest % 4 == 0 ? 4 : rest % 2 == 0 ? 2 : rest % 3 == 0 ? 3 : 5;
    per_point += p == 2 ? 5.0 : p == 4 ? 9.5 : p == 3 ? 9.3 : 15.0;
    rest /= p;
    span *= p;
    if (rest > 1) calls += span;
  }
  return per_point * size + 29.0 * calls + 63.0;
}

// The smooth complex FFT length >= need with the lowest estimated cost (a power of two is always
// a candidate, so the search ends there).
uint32_t best_fft_size(uint32_t need) {
  if (need < 2) need = 2;  // KISS length 1 would take the allocating generic butterfly
  uint32_t pow2 = 2;
  while (pow2 < need) pow2 *= 2;
  uint32_t best = pow2;
  double best_cost = kiss_fft_cost(pow2);
  for (uint32_t size = need; size < pow2; ++size) {
    if (!is_smooth(size)) continue;
    const double cost = kiss_fft_cost(size);
    if (cost < best_cost) {
      best = size;
      best_cost = cost;
    }
  }
  return best;
}

uint32_t bluestein_fft_size(uint32_t n, bool half) {
  return half ? best_fft_size(n - 1) : best_fft_size(n + n / 2);
}

size_t kiss_plan_bytes(uint32_t size) {
  size_t bytes = 0;  // mem = NULL and *lenmem = 0: KISS only reports the size
  kiss_fft_alloc(static_cast<int>(size), 0, nullptr, &bytes);
  return bytes;
}

size_t kiss_real_plan_bytes(uint32_t n, int inverse) {
  size_t bytes = 0;
  kiss_fftr_alloc(static_cast<int>(n), inverse, nullptr, &bytes);
  return bytes;
}

}  // namespace

bool RealFft::supports(Algorithm algorithm, uint32_t n) {
  if (n == 0 || n > kMaxLength) return false;
  switch (algorithm) {
    case Algorithm::kDirect:
      return n <= kMaxDirectLength;
    case Algorithm::kKissReal:
      return n % 2 == 0 && n >= 4 && is_smooth(n / 2);
    case Algorithm::kKissComplex:
      return n % 2 == 1 && n >= 3 && is_smooth(n);
    case Algorithm::kBluesteinReal:
      return n >= 2;
    case Algorithm::kBluesteinHalf:
      return n % 2 == 0;
    case Algorithm::kFactoredHalf: {
      if (n % 2 != 0) return false;
      const uint32_t q = smooth_part(n / 2);
      const uint32_t p = n / 2 / q;
      return q >= 2 && p >= 7 && p <= kMaxFactoredPart;
    }
  }
  return false;
}

namespace {

// Estimated cost of one transform (forward and inverse cost about the same) in the units of
// kiss_fft_cost. The terms outside KISS were fitted to scalar timings (-O2 -fno-tree-vectorize) on
// x86-64 for n <= 600: a direct matrix element is 2 multiply-adds plus 2 loads (4.4), KISS-based
// paths carry a fixed 45..95 for their own loops and calls, Bluestein 2 per point of the
// pointwise product. With it the chosen algorithm was never more than 11% slower than the
// fastest one there. It counts scalar operations on purpose: with SIMD the direct loops run up to
// 2.5x faster than estimated (n ~ 150..300 at -O2 on x86-64), but the matrix takes n^2 bytes,
// which an ECU cache would not hold, so the estimate stays conservative.
double estimated_cost(int algorithm, uint32_t n) {
  const uint32_t pairs = (n + 1) / 2 - 1;  // whole sine/cosine row pairs
  switch (algorithm) {
    case 0:  // kDirect
      return 4.4 * pairs * static_cast<double>(direct_stride(n)) + 8.0 * n + 45.0;
    case 1:  // kKissReal
      return kiss_fft_cost(n / 2) + 45.0;
    case 2:  // kKissComplex
      return kiss_fft_cost(n) + 60.0;
    case 3: {  // kBluesteinReal
      const uint32_t size = bluestein_fft_size(n, false);
      return 2.0 * kiss_fft_cost(size) + 2.0 * size + 95.0;
    }
    case 4: {  // kBluesteinHalf
      const uint32_t size = bluestein_fft_size(n, true);
      return 2.0 * kiss_fft_cost(size) + 2.0 * size + 95.0;
    }
    default: {  // kFactoredHalf
      // 8 flops per complex multiply-add in the two matrix stages and the twiddles, on the
      // vector kernels, so divided by their lanes; the gather and the split are scalar.
      const uint32_t h = n / 2;
      const uint32_t q = smooth_part(h);
      const uint32_t p = h / q;
      const double lanes = kernels::best_kernels().lanes;
      const double matrix = static_cast<double>(q) * padded_row(p) * (p + q + 1);
      return 8.0 * matrix / lanes + 12.0 * h + 95.0;
    }
  }
}

// Where each piece of a plan lives. carve() runs on a measuring Arena for required_bytes and on
// the caller's memory for init, so the two can never disagree.
struct Layout {
  uint32_t fft_size = 0;
  void* forward_plan = nullptr;
  size_t forward_plan_bytes = 0;
  void* inverse_plan = nullptr;
  size_t inverse_plan_bytes = 0;
  float* table = nullptr;
  float* accumulators = nullptr;
  ComplexFloat* chirp = nullptr;
  ComplexFloat* kernel = nullptr;
  ComplexFloat* twiddles = nullptr;
  ComplexFloat* work_a = nullptr;
  ComplexFloat* work_b = nullptr;
  float* dft_p = nullptr;
  float* dft_q = nullptr;
  float* stage_twiddles = nullptr;
  float* stage_a = nullptr;
  float* stage_b = nullptr;
};

Layout carve(uint32_t n, int algorithm, Arena& arena) {
  Layout l;
  const uint32_t h = n / 2;
  const size_t pairs = (n + 1) / 2 - 1;
  switch (algorithm) {
    case 0:  // kDirect
      l.table = arena.allocate<float>(2 * pairs * direct_stride(n));
      l.accumulators = arena.allocate<float>(2 * direct_stride(n));
      break;
    case 1:  // kKissReal
      l.forward_plan_bytes = kiss_real_plan_bytes(n, 0);
      l.forward_plan = arena.allocate_bytes(l.forward_plan_bytes);
      l.inverse_plan_bytes = kiss_real_plan_bytes(n, 1);
      l.inverse_plan = arena.allocate_bytes(l.inverse_plan_bytes);
      break;
    case 2:  // kKissComplex
      l.fft_size = n;
      break;
    case 3:  // kBluesteinReal
      l.fft_size = bluestein_fft_size(n, false);
      l.chirp = arena.allocate<ComplexFloat>(n);
      break;
    case 4:  // kBluesteinHalf
      l.fft_size = bluestein_fft_size(n, true);
      l.chirp = arena.allocate<ComplexFloat>(h);
      l.twiddles = arena.allocate<ComplexFloat>(h / 2 + 1);
      break;
    default: {  // kFactoredHalf
      const uint32_t q = smooth_part(h);
      const size_t row = padded_row(h / q);
      l.twiddles = arena.allocate<ComplexFloat>(h / 2 + 1);
      l.dft_p = arena.allocate<float>(2 * size_t{h / q} * row);
      l.dft_q = arena.allocate<float>(2 * size_t{q} * q);
      l.stage_twiddles = arena.allocate<float>(2 * size_t{q} * row);
      l.stage_a = arena.allocate<float>(2 * size_t{q} * row);
      l.stage_b = arena.allocate<float>(2 * size_t{q} * row);
      l.work_a = arena.allocate<ComplexFloat>(h);
      break;
    }
  }
  if (l.fft_size != 0) {
    l.forward_plan_bytes = kiss_plan_bytes(l.fft_size);
    l.forward_plan = arena.allocate_bytes(l.forward_plan_bytes);
    if (algorithm != 2) l.kernel = arena.allocate<ComplexFloat>(l.fft_size);
    l.work_a = arena.allocate<ComplexFloat>(l.fft_size);
    l.work_b = arena.allocate<ComplexFloat>(l.fft_size);
  }
  return l;
}

}  // namespace

// Only called for 1 <= n <= kMaxLength, where kDirect (n <= 2048) or Bluestein (n >= 2) applies.
RealFft::Algorithm RealFft::choose(uint32_t n) {
  int best = -1;
  double best_cost = 0;
  for (int a = 0; a < kAlgorithmCount; ++a) {
    if (!supports(static_cast<Algorithm>(a), n)) continue;
    const double cost = estimated_cost(a, n);
    if (best < 0 || cost < best_cost) {
      best = a;
      best_cost = cost;
    }
  }
  return static_cast<Algorithm>(best);
}

size_t RealFft::required_bytes(uint32_t n, Algorithm algorithm) {
  if (!supports(algorithm, n)) return 0;
  Arena arena = Arena::measuring();
  carve(n, static_cast<int>(algorithm), arena);
  return arena.used();
}

size_t RealFft::required_bytes(uint32_t n) {
  if (n == 0 || n > kMaxLength) return 0;
  return required_bytes(n, choose(n));
}

Status RealFft::init(uint32_t n, MutableByteSpan memory) {
  if (n == 0 || n > kMaxLength) {
    n_ = 0;
    return Status::Error(ErrorCode::kFftUnsupported, "real FFT");
  }
  return init(n, choose(n), memory);
}

Status RealFft::init(uint32_t n, Algorithm algorithm, MutableByteSpan memory) {
  n_ = 0;  // unusable until fully built
  if (!supports(algorithm, n)) return Status::Error(ErrorCode::kFftUnsupported, "real FFT");
  if (reinterpret_cast<uintptr_t>(memory.data) % Arena::kAlignment != 0) {
    return Status::Error(ErrorCode::kArenaMisaligned, "real FFT");
  }
  if (memory.data == nullptr || memory.size < required_bytes(n, algorithm)) {
    return Status::Error(ErrorCode::kArenaTooSmall, "real FFT");
  }
  Arena arena(memory);
  const Layout l = carve(n, static_cast<int>(algorithm), arena);
  if (arena.overflowed()) return Status::Error(ErrorCode::kArenaTooSmall, "real FFT");

  const uint32_t h = n / 2;
  const uint32_t pairs = (n + 1) / 2 - 1;
  if (l.forward_plan != nullptr) {
    size_t bytes = l.forward_plan_bytes;
    const void* plan =
        algorithm == Algorithm::kKissReal
            ? static_cast<void*>(kiss_fftr_alloc(static_cast<int>(n), 0, l.forward_plan, &bytes))
            : static_cast<void*>(
                  kiss_fft_alloc(static_cast<int>(l.fft_size), 0, l.forward_plan, &bytes));
    if (plan != l.forward_plan) return Status::Error(ErrorCode::kArenaTooSmall, "real FFT");
  }
  if (l.inverse_plan != nullptr) {
    size_t bytes = l.inverse_plan_bytes;
    if (kiss_fftr_alloc(static_cast<int>(n), 1, l.inverse_plan, &bytes) != l.inverse_plan) {
      return Status::Error(ErrorCode::kArenaTooSmall, "real FFT");
    }
  }
  if (l.table != nullptr) {
    // Row j-1 holds cos / sin(2 pi j k / n) for k = 0..h, zero-padded to the stride; the sine
    // rows follow all cosine rows.
    const size_t stride = direct_stride(n);
    float* sines = l.table + pairs * stride;
    for (uint32_t j = 1; j <= pairs; ++j) {
      for (uint32_t k = 0; k < stride; ++k) {
        const ComplexFloat w = k <= h ? unit_root(uint64_t{j} * k, n) : ComplexFloat{0, 0};
        l.table[(j - 1) * stride + k] = w.re;
        sines[(j - 1) * stride + k] = w.im;
      }
    }
  }
  if (l.chirp != nullptr) {
    const uint32_t length = algorithm == Algorithm::kBluesteinHalf ? h : n;  // L
    for (uint32_t i = 0; i < length; ++i) {
      // e^{i pi i^2 / L}; reducing i^2 mod 2L keeps the double argument small and exact.
      l.chirp[i] = unit_root((uint64_t{i} * i) % (2 * uint64_t{length}), 2 * uint64_t{length});
    }
    // Kernel: c_l at lag l for l = 0..out-1 and at M - l for l = 1..in-1 (zero elsewhere), the
    // lags a forward transform reads; the inverse of kBluesteinReal uses it mirrored.
    const uint32_t size = l.fft_size;
    const uint32_t outputs = algorithm == Algorithm::kBluesteinHalf ? h : h + 1;
    // work_a is set: a chirp comes with fft_size >= 2 (best_fft_size), which the analyzer
    // does not follow through that function's loop.
    // NOLINTBEGIN(clang-analyzer-core.CallAndMessage)
    for (uint32_t i = 0; i < size; ++i) l.work_a[i] = ComplexFloat{0, 0};
    for (uint32_t i = 0; i < outputs; ++i) l.work_a[i] = l.chirp[i];
    for (uint32_t i = 1; i < length; ++i) l.work_a[size - i] = l.chirp[i];
    // NOLINTEND(clang-analyzer-core.CallAndMessage)
    kiss_fft(static_cast<kiss_fft_cfg>(l.forward_plan), as_kiss(l.work_a), as_kiss(l.work_b));
    for (uint32_t i = 0; i < size; ++i) {
      l.kernel[i] = ComplexFloat{static_cast<float>(double{l.work_b[i].re} / size),
                                 static_cast<float>(double{l.work_b[i].im} / size)};
    }
  }
  if (l.dft_p != nullptr) {
    // e^{-2 pi i jk / L} = conj(unit_root(jk, L)); rows padded with zeros to padded_row(P).
    const uint32_t q = smooth_part(h);
    const uint32_t p = h / q;
    const uint32_t row = padded_row(p);
    const auto fill = [](float* matrix, uint32_t rows, uint32_t cols, uint32_t stride,
                         uint32_t length) {
      float* imaginary = matrix + size_t{rows} * stride;
      for (uint32_t r = 0; r < rows; ++r) {
        for (uint32_t c = 0; c < stride; ++c) {
          const ComplexFloat w = c < cols ? unit_root(uint64_t{r} * c, length) : ComplexFloat{0, 0};
          matrix[size_t{r} * stride + c] = w.re;
          imaginary[size_t{r} * stride + c] = -w.im;
        }
      }
    };
    fill(l.dft_p, p, p, row, p);           // [n1][k1]: e^{-2 pi i n1 k1 / P}
    fill(l.dft_q, q, q, q, q);             // [k2][n2]: e^{-2 pi i n2 k2 / Q}
    fill(l.stage_twiddles, q, p, row, h);  // [n2][k1]: e^{-2 pi i n2 k1 / m}
    for (size_t i = 0; i < 2 * size_t{q} * row; ++i) l.stage_a[i] = l.stage_b[i] = 0.0f;
  }
  if (l.twiddles != nullptr) {
    for (uint32_t k = 0; k <= h / 2; ++k) {
      // -i e^{-2 pi i k / n} / 2 = (-sin, -cos) / 2, folding the split's 1/2 and -i.
      const ComplexFloat w = unit_root(k, n);
      l.twiddles[k] = ComplexFloat{-0.5f * w.im, -0.5f * w.re};
    }
  }

  algorithm_ = algorithm;
  fft_size_ = l.fft_size;
  forward_plan_ = l.forward_plan;
  inverse_plan_ = l.inverse_plan;
  table_ = l.table;
  accumulators_ = l.accumulators;
  chirp_ = l.chirp;
  kernel_ = l.kernel;
  twiddles_ = l.twiddles;
  work_a_ = l.work_a;
  work_b_ = l.work_b;
  factor_q_ = smooth_part(h == 0 ? 1 : h);
  factor_p_ = h == 0 ? 0 : h / factor_q_;
  padded_p_ = padded_row(factor_p_);
  dft_p_ = l.dft_p;
  dft_q_ = l.dft_q;
  stage_twiddles_ = l.stage_twiddles;
  stage_a_ = l.stage_a;
  stage_b_ = l.stage_b;
  kernels_ = &kernels::best_kernels();
  n_ = n;
  return Status::Ok();
}

void RealFft::forward(const float* in, ComplexFloat* out) {
  if (n_ == 0) return;  // not (successfully) initialized
  switch (algorithm_) {
    case Algorithm::kDirect:
      return forward_direct(in, out);
    case Algorithm::kKissReal:
      return kiss_fftr(static_cast<kiss_fftr_cfg>(forward_plan_), in, as_kiss(out));
    case Algorithm::kKissComplex:
      return forward_kiss_complex(in, out);
    case Algorithm::kBluesteinReal:
      return forward_bluestein_real(in, out);
    case Algorithm::kBluesteinHalf:
      return forward_bluestein_half(in, out);
    case Algorithm::kFactoredHalf:
      return forward_factored_half(in, out);
  }
}

void RealFft::inverse(const ComplexFloat* in, float* out) {
  if (n_ == 0) return;
  switch (algorithm_) {
    case Algorithm::kDirect:
      return inverse_direct(in, out);
    case Algorithm::kKissReal:
      // kiss_fftri reads only Re of bins 0 and n/2 and does not write its input.
      return kiss_fftri(static_cast<kiss_fftr_cfg>(inverse_plan_), as_kiss(in), out);
    case Algorithm::kKissComplex:
      return inverse_kiss_complex(in, out);
    case Algorithm::kBluesteinReal:
      return inverse_bluestein_real(in, out);
    case Algorithm::kBluesteinHalf:
      return inverse_bluestein_half(in, out);
    case Algorithm::kFactoredHalf:
      return inverse_factored_half(in, out);
  }
}

void RealFft::forward_kiss_complex(const float* in, ComplexFloat* out) {
  const uint32_t n = n_;
  ComplexFloat* a = work_a_;
  for (uint32_t j = 0; j < n; ++j) a[j] = ComplexFloat{in[j], 0};
  kiss_fft(static_cast<kiss_fft_cfg>(forward_plan_), as_kiss(work_a_), as_kiss(work_b_));
  const ComplexFloat* b = work_b_;
  for (uint32_t k = 0; k <= n / 2; ++k) out[k] = b[k];
  out[0].im = 0;
}

void RealFft::inverse_kiss_complex(const ComplexFloat* in, float* out) {
  // n odd. x = Re(conj(FFT(conj X))) = Re(FFT(conj X)) over the Hermitian-extended spectrum.
  const uint32_t n = n_;
  ComplexFloat* a = work_a_;
  a[0] = ComplexFloat{in[0].re, 0};
  for (uint32_t k = 1; k <= n / 2; ++k) {
    a[k] = ComplexFloat{in[k].re, -in[k].im};
    a[n - k] = in[k];
  }
  kiss_fft(static_cast<kiss_fft_cfg>(forward_plan_), as_kiss(work_a_), as_kiss(work_b_));
  const ComplexFloat* b = work_b_;
  for (uint32_t j = 0; j < n; ++j) out[j] = b[j].re;
}

}  // namespace flipnet

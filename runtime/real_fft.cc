// Real FFT without heap use after init.
//
// KISS FFT allocates inside a transform for any prime factor other than 2, 3, 5 (its generic
// butterfly mallocs a scratch row) and for in-place calls, and has no allocation-free mode for
// those lengths. So KISS is only called out-of-place on {2,3,5}-smooth lengths, and every other
// length goes through code written here: a precomputed DFT matrix (small n) or Bluestein's
// chirp-z transform, hand-written on top of a smooth-length KISS FFT with the chirp and its
// spectrum precomputed at init in the caller's memory.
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
// init() estimates the operation count of every valid algorithm and takes the cheapest (see
// estimated_cost). Bluestein's M is any {2,3,5}-smooth size >= the lag span, not only a power of
// two: KISS is allocation-free on those too and e.g. n = 349 needs M = 540 instead of 1024.
//
// Bluestein, with c_l = e^{i pi l^2 / L}: e^{-2 pi i j k / L} = conj(c_j) conj(c_k) c_{j-k}, so
// y_j = sum_k u_k e^{-2 pi i j k / L} = conj(c_j) (u conj(c) * c)_j, a linear convolution done
// as a length-M cyclic one. The inverse FFT of that convolution is computed as the forward FFT of
// the conjugate, so one KISS plan serves both FFTs and the conjugations fold into loops that run
// anyway.
#include "runtime/real_fft.h"

#include <kiss_fft.h>
#include <kiss_fftr.h>

#include <cmath>

#include "runtime/arena.h"

namespace flipnet {
namespace {

static_assert(sizeof(ComplexFloat) == sizeof(kiss_fft_cpx), "KISS must use float");
static_assert(alignof(ComplexFloat) == alignof(kiss_fft_cpx), "KISS must use float");

// Keeps every size_t and int computation far from overflow, also on 32-bit targets.
constexpr uint32_t kMaxLength = 1u << 20;
constexpr double kTwoPi = 6.283185307179586476925286766559;

kiss_fft_cpx* as_kiss(ComplexFloat* p) { return reinterpret_cast<kiss_fft_cpx*>(p); }
const kiss_fft_cpx* as_kiss(const ComplexFloat* p) {
  return reinterpret_cast<const kiss_fft_cpx*>(p);
}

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

bool is_smooth(uint32_t size) {
  if (size == 0) return false;
  while (size % 2 == 0) size /= 2;
  while (size % 3 == 0) size /= 3;
  while (size % 5 == 0) size /= 5;
  return size == 1;
}

// Estimated cost of one KISS complex FFT of a smooth `size`, in flop-like units: radices in the
// order kf_factor picks them (4s, then 2, 3, 5), flops per point per stage counted from kf_bfly*
// (2: 5, 4: 9.5, 3: 9.3, 5: 15), plus a per-call overhead for kf_work's recursion.
double kiss_fft_cost(uint32_t size) {
  double per_point = 0;
  double calls = 1;
  double span = 1;
  uint32_t rest = size;
  while (rest > 1) {
    uint32_t p = rest % 4 == 0 ? 4 : rest % 2 == 0 ? 2 : rest % 3 == 0 ? 3 : 5;
    per_point += p == 2 ? 5.0 : p == 4 ? 9.5 : p == 3 ? 9.3 : 15.0;
    rest /= p;
    span *= p;
    if (rest > 1) calls += span;
  }
  return per_point * size + 20.0 * calls + 40.0;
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
      return true;
    case Algorithm::kKissReal:
      return n % 2 == 0 && n >= 4 && is_smooth(n / 2);
    case Algorithm::kKissComplex:
      return n % 2 == 1 && n >= 3 && is_smooth(n);
    case Algorithm::kBluesteinReal:
      return n >= 2;
    case Algorithm::kBluesteinHalf:
      return n % 2 == 0;
  }
  return false;
}

namespace {

// Estimated flop-like cost of one transform (forward and inverse cost about the same). Loops of
// our own count one unit per real multiply or add; KISS FFTs as kiss_fft_cost. The direct matrix
// loops are contiguous multiply-adds, the rest is loads and stores, hence no memory term.
double estimated_cost(int algorithm, uint32_t n) {
  const double h = n / 2;
  const double pairs = (n + 1) / 2 - 1;
  switch (algorithm) {
    case 0:  // kDirect
      return 4.0 * pairs * (h + 1) + 2.0 * n;
    case 1:  // kKissReal
      return kiss_fft_cost(n / 2) + 10.0 * h;
    case 2:  // kKissComplex
      return kiss_fft_cost(n) + 2.0 * n;
    case 3: {  // kBluesteinReal
      const uint32_t size = bluestein_fft_size(n, false);
      return 2.0 * kiss_fft_cost(size) + 8.0 * size + 8.0 * n;
    }
    default: {  // kBluesteinHalf
      const uint32_t size = bluestein_fft_size(n, true);
      return 2.0 * kiss_fft_cost(size) + 8.0 * size + 22.0 * h;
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
};

Layout carve(uint32_t n, int algorithm, Arena& arena) {
  Layout l;
  const uint32_t h = n / 2;
  const size_t pairs = (n + 1) / 2 - 1;
  switch (algorithm) {
    case 0:  // kDirect
      l.table = arena.allocate<float>(2 * pairs * (h + 1));
      l.accumulators = arena.allocate<float>(2 * (size_t{h} + 1));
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
    default:  // kBluesteinHalf
      l.fft_size = bluestein_fft_size(n, true);
      l.chirp = arena.allocate<ComplexFloat>(h);
      l.twiddles = arena.allocate<ComplexFloat>(h / 2 + 1);
      break;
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

RealFft::Algorithm RealFft::choose(uint32_t n) {
  int best = 0;  // kDirect supports every n
  double best_cost = estimated_cost(0, n);
  for (int a = 1; a < kAlgorithmCount; ++a) {
    if (!supports(static_cast<Algorithm>(a), n)) continue;
    const double cost = estimated_cost(a, n);
    if (cost < best_cost) {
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
  if (!supports(Algorithm::kDirect, n)) return 0;
  return required_bytes(n, choose(n));
}

Status RealFft::init(uint32_t n, MutableByteSpan memory) {
  if (!supports(Algorithm::kDirect, n)) {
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
    // Row j-1 holds cos / sin(2 pi j k / n) for k = 0..h; sines follow all cosine rows.
    float* sines = l.table + size_t{pairs} * (h + 1);
    for (uint32_t j = 1; j <= pairs; ++j) {
      for (uint32_t k = 0; k <= h; ++k) {
        const ComplexFloat w = unit_root(uint64_t{j} * k, n);
        l.table[size_t{j - 1} * (h + 1) + k] = w.re;
        sines[size_t{j - 1} * (h + 1) + k] = w.im;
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
    for (uint32_t i = 0; i < size; ++i) l.work_a[i] = ComplexFloat{0, 0};
    for (uint32_t i = 0; i < outputs; ++i) l.work_a[i] = l.chirp[i];
    for (uint32_t i = 1; i < length; ++i) l.work_a[size - i] = l.chirp[i];
    kiss_fft(static_cast<kiss_fft_cfg>(l.forward_plan), as_kiss(l.work_a), as_kiss(l.work_b));
    for (uint32_t i = 0; i < size; ++i) {
      l.kernel[i] = ComplexFloat{static_cast<float>(double{l.work_b[i].re} / size),
                                 static_cast<float>(double{l.work_b[i].im} / size)};
    }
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
  n_ = n;
  return Status::Ok();
}

void RealFft::forward(const float* in, ComplexFloat* out) {
  switch (algorithm_) {
    case Algorithm::kDirect:
      if (n_ != 0) forward_direct(in, out);
      return;
    case Algorithm::kKissReal:
      if (n_ != 0) kiss_fftr(static_cast<kiss_fftr_cfg>(forward_plan_), in, as_kiss(out));
      return;
    case Algorithm::kKissComplex:
      if (n_ != 0) forward_kiss_complex(in, out);
      return;
    case Algorithm::kBluesteinReal:
      if (n_ != 0) forward_bluestein_real(in, out);
      return;
    case Algorithm::kBluesteinHalf:
      if (n_ != 0) forward_bluestein_half(in, out);
      return;
  }
}

void RealFft::inverse(const ComplexFloat* in, float* out) {
  switch (algorithm_) {
    case Algorithm::kDirect:
      if (n_ != 0) inverse_direct(in, out);
      return;
    case Algorithm::kKissReal:
      // kiss_fftri reads only Re of bins 0 and n/2 and does not write its input.
      if (n_ != 0) kiss_fftri(static_cast<kiss_fftr_cfg>(inverse_plan_), as_kiss(in), out);
      return;
    case Algorithm::kKissComplex:
      if (n_ != 0) inverse_kiss_complex(in, out);
      return;
    case Algorithm::kBluesteinReal:
      if (n_ != 0) inverse_bluestein_real(in, out);
      return;
    case Algorithm::kBluesteinHalf:
      if (n_ != 0) inverse_bluestein_half(in, out);
      return;
  }
}

void RealFft::forward_direct(const float* in, ComplexFloat* out) {
  const uint32_t n = n_;
  const uint32_t h = n / 2;
  const uint32_t pairs = (n + 1) / 2 - 1;
  const size_t width = size_t{h} + 1;
  float* __restrict re = accumulators_;
  float* __restrict im = accumulators_ + width;
  for (size_t k = 0; k < width; ++k) {
    re[k] = in[0];
    im[k] = 0;
  }
  if (n % 2 == 0 && n >= 2) {
    for (size_t k = 0; k < width; k += 2) re[k] += in[h];
    for (size_t k = 1; k < width; k += 2) re[k] -= in[h];
  }
  const float* __restrict cosines = table_;
  const float* __restrict sines = table_ + pairs * width;
  for (uint32_t j = 1; j <= pairs; ++j) {
    const float sum = in[j] + in[n - j];
    const float difference = in[n - j] - in[j];
    const float* __restrict c = cosines + (j - 1) * width;
    const float* __restrict s = sines + (j - 1) * width;
    for (size_t k = 0; k < width; ++k) {
      re[k] += sum * c[k];
      im[k] += difference * s[k];
    }
  }
  for (size_t k = 0; k < width; ++k) out[k] = ComplexFloat{re[k], im[k]};
}

void RealFft::inverse_direct(const ComplexFloat* in, float* out) {
  const uint32_t n = n_;
  const uint32_t h = n / 2;
  const uint32_t pairs = (n + 1) / 2 - 1;
  const size_t width = size_t{h} + 1;
  // a[j] = even part (cosines), b[j] = odd part (sines) of out[j]; out[n-j] = a[j] - b[j].
  float* __restrict a = accumulators_;
  float* __restrict b = accumulators_ + width;
  for (size_t j = 0; j < width; ++j) {
    a[j] = in[0].re;
    b[j] = 0;
  }
  if (n % 2 == 0 && n >= 2) {
    for (size_t j = 0; j < width; j += 2) a[j] += in[h].re;
    for (size_t j = 1; j < width; j += 2) a[j] -= in[h].re;
  }
  const float* __restrict cosines = table_;
  const float* __restrict sines = table_ + pairs * width;
  for (uint32_t k = 1; k <= pairs; ++k) {
    const float re = 2 * in[k].re;
    const float im = 2 * in[k].im;
    const float* __restrict c = cosines + (k - 1) * width;  // the matrix is symmetric in j, k
    const float* __restrict s = sines + (k - 1) * width;
    for (size_t j = 0; j < width; ++j) {
      a[j] += re * c[j];
      b[j] -= im * s[j];
    }
  }
  out[0] = a[0];
  for (uint32_t j = 1; j <= pairs; ++j) {
    out[j] = a[j] + b[j];
    out[n - j] = a[j] - b[j];
  }
  if (n % 2 == 0 && n >= 2) out[h] = a[h];
}

void RealFft::forward_kiss_complex(const float* in, ComplexFloat* out) {
  const uint32_t n = n_;
  ComplexFloat* __restrict a = work_a_;
  for (uint32_t j = 0; j < n; ++j) a[j] = ComplexFloat{in[j], 0};
  kiss_fft(static_cast<kiss_fft_cfg>(forward_plan_), as_kiss(work_a_), as_kiss(work_b_));
  const ComplexFloat* __restrict b = work_b_;
  for (uint32_t k = 0; k <= n / 2; ++k) out[k] = b[k];
  out[0].im = 0;
}

void RealFft::inverse_kiss_complex(const ComplexFloat* in, float* out) {
  // n odd. x = Re(conj(FFT(conj X))) = Re(FFT(conj X)) over the Hermitian-extended spectrum.
  const uint32_t n = n_;
  ComplexFloat* __restrict a = work_a_;
  a[0] = ComplexFloat{in[0].re, 0};
  for (uint32_t k = 1; k <= n / 2; ++k) {
    a[k] = ComplexFloat{in[k].re, -in[k].im};
    a[n - k] = in[k];
  }
  kiss_fft(static_cast<kiss_fft_cfg>(forward_plan_), as_kiss(work_a_), as_kiss(work_b_));
  const ComplexFloat* __restrict b = work_b_;
  for (uint32_t j = 0; j < n; ++j) out[j] = b[j].re;
}

// work_b = FFT(conj(FFT(work_a) * kernel)), i.e. M conj(IFFT(FFT(a) FFT(K)) / M), the conjugate of
// the cyclic convolution of work_a with the kernel. `mirrored_kernel` uses K[-l] instead of K[l]
// (its FFT is the kernel FFT read at -f). Overwrites work_a.
void RealFft::bluestein_convolve(bool mirrored_kernel) {
  const auto plan = static_cast<kiss_fft_cfg>(forward_plan_);
  kiss_fft(plan, as_kiss(work_a_), as_kiss(work_b_));
  const uint32_t size = fft_size_;
  ComplexFloat* __restrict a = work_a_;
  const ComplexFloat* __restrict b = work_b_;
  const ComplexFloat* __restrict k = kernel_;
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
  const ComplexFloat* __restrict c = chirp_;
  ComplexFloat* __restrict a = work_a_;
  for (uint32_t j = 0; j < n; ++j) a[j] = ComplexFloat{in[j] * c[j].re, -in[j] * c[j].im};
  for (uint32_t j = n; j < size; ++j) a[j] = ComplexFloat{0, 0};
  bluestein_convolve(false);
  // X_k = conj(c_k) conj(work_b_k) = conj(c_k work_b_k).
  const ComplexFloat* __restrict b = work_b_;
  for (uint32_t k = 0; k <= n / 2; ++k) {
    out[k] = ComplexFloat{c[k].re * b[k].re - c[k].im * b[k].im,
                          -(c[k].re * b[k].im + c[k].im * b[k].re)};
  }
  out[0].im = 0;
  if (n % 2 == 0) out[n / 2].im = 0;
}

void RealFft::inverse_bluestein_real(const ComplexFloat* in, float* out) {
  // out_j = Re sum_{k=0}^{h} w_k X_k e^{+2 pi i j k / n} = Re sum_k (w_k conj X_k) e^{-2 pi i j k/n}
  // with w = 1 for bins 0 and n/2 (real parts only), 2 otherwise: inputs 0..h, outputs 0..n-1,
  // the mirror image of the forward lag range.
  const uint32_t n = n_;
  const uint32_t h = n / 2;
  const uint32_t pairs = (n + 1) / 2 - 1;
  const uint32_t size = fft_size_;
  const ComplexFloat* __restrict c = chirp_;
  ComplexFloat* __restrict a = work_a_;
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
  const ComplexFloat* __restrict b = work_b_;
  for (uint32_t j = 0; j < n; ++j) out[j] = c[j].re * b[j].re - c[j].im * b[j].im;
}

void RealFft::forward_bluestein_half(const float* in, ComplexFloat* out) {
  const uint32_t m = n_ / 2;
  const uint32_t size = fft_size_;
  const ComplexFloat* __restrict c = chirp_;
  ComplexFloat* __restrict a = work_a_;
  for (uint32_t j = 0; j < m; ++j) {
    const float zr = in[2 * j];
    const float zi = in[2 * j + 1];
    a[j] = ComplexFloat{zr * c[j].re + zi * c[j].im, zi * c[j].re - zr * c[j].im};  // z conj(c)
  }
  for (uint32_t j = m; j < size; ++j) a[j] = ComplexFloat{0, 0};
  bluestein_convolve(false);
  // Z_k = conj(c_k work_b_k); then X_k = E + T and X_{m-k} = conj(E - T) with
  // E = (Z_k + conj Z_{m-k}) / 2 and T = (-i e^{-2 pi i k / n} / 2) (Z_k - conj Z_{m-k}).
  const ComplexFloat* __restrict b = work_b_;
  const ComplexFloat* __restrict t = twiddles_;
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
  const ComplexFloat* __restrict c = chirp_;
  const ComplexFloat* __restrict t = twiddles_;
  ComplexFloat* __restrict a = work_a_;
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
  const ComplexFloat* __restrict b = work_b_;
  for (uint32_t j = 0; j < m; ++j) {
    out[2 * j] = c[j].re * b[j].re - c[j].im * b[j].im;
    out[2 * j + 1] = c[j].re * b[j].im + c[j].im * b[j].re;
  }
}

}  // namespace flipnet

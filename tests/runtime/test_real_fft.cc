// RealFft against a naive double-precision DFT, for every algorithm it can pick, plus the
// properties the control path relies on: no heap use after init, no writes outside the buffers,
// identical results on every call, and clean failures on bad memory.
#include "runtime/real_fft.h"

#include <kiss_fft.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "tests/support/allocation_counter.h"

namespace flipnet {

// Lets the tests force each algorithm, so every one is checked on every length, not only on the
// lengths where init() happens to choose it.
struct RealFftTestAccess {
  static constexpr int kAlgorithms = RealFft::kAlgorithmCount;
  static bool supports(int algorithm, uint32_t n) {
    return RealFft::supports(static_cast<RealFft::Algorithm>(algorithm), n);
  }
  static size_t required_bytes(int algorithm, uint32_t n) {
    return RealFft::required_bytes(n, static_cast<RealFft::Algorithm>(algorithm));
  }
  static Status init(RealFft& fft, int algorithm, uint32_t n, MutableByteSpan memory) {
    return fft.init(n, static_cast<RealFft::Algorithm>(algorithm), memory);
  }
};

namespace {

using Access = RealFftTestAccess;
constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kTolerance = 1e-5;
constexpr int kUseChoice = -1;  // init through the public API
const char* const kAlgorithmNames[] = {"direct",         "kiss-real",      "kiss-complex",
                                       "bluestein-real", "bluestein-half", "factored-half"};

// 16-byte aligned bytes followed by a canary, to catch writes past the end.
class GuardedBuffer {
 public:
  static constexpr size_t kGuard = 64;
  static constexpr uint8_t kCanary = 0xA5;
  explicit GuardedBuffer(size_t size) : raw_(size + kGuard + 16, kCanary), size_(size) {
    const auto address = reinterpret_cast<uintptr_t>(raw_.data());
    data_ = raw_.data() + ((16 - address % 16) % 16);
  }
  MutableByteSpan span() { return MutableByteSpan(data_, size_); }
  uint8_t* data() { return data_; }
  bool guard_intact() const {
    for (size_t i = 0; i < kGuard; ++i) {
      if (data_[size_ + i] != kCanary) return false;
    }
    return true;
  }

 private:
  std::vector<uint8_t> raw_;
  uint8_t* data_;
  size_t size_;
};

// A plan together with its memory.
struct Plan {
  explicit Plan(uint32_t n, int algorithm = kUseChoice)
      : memory(algorithm == kUseChoice ? RealFft::required_bytes(n)
                                       : Access::required_bytes(algorithm, n)) {
    status = algorithm == kUseChoice ? fft.init(n, memory.span())
                                     : Access::init(fft, algorithm, n, memory.span());
  }
  GuardedBuffer memory;
  RealFft fft;
  Status status;
};

std::vector<float> random_signal(uint32_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  std::vector<float> x(n);
  for (float& v : x) v = uniform(rng);
  return x;
}

struct ComplexDouble {
  double re;
  double im;
};

std::vector<ComplexDouble> naive_rfft(const std::vector<float>& x) {
  const size_t n = x.size();
  std::vector<ComplexDouble> out(n / 2 + 1);
  for (size_t k = 0; k < out.size(); ++k) {
    double re = 0, im = 0;
    for (size_t j = 0; j < n; ++j) {
      const double angle = kTwoPi * static_cast<double>((j * k) % n) / static_cast<double>(n);
      re += x[j] * std::cos(angle);
      im -= x[j] * std::sin(angle);
    }
    out[k] = {re, im};
  }
  return out;
}

// n * numpy.fft.irfft(X, n): Im of bin 0 and (n even) bin n/2 do not enter.
std::vector<double> naive_c2r(const std::vector<ComplexFloat>& spectrum, size_t n) {
  std::vector<double> out(n);
  const size_t pairs = (n + 1) / 2 - 1;
  for (size_t j = 0; j < n; ++j) {
    double sum = spectrum[0].re;
    for (size_t k = 1; k <= pairs; ++k) {
      const double angle = kTwoPi * static_cast<double>((j * k) % n) / static_cast<double>(n);
      sum += 2 * (spectrum[k].re * std::cos(angle) - spectrum[k].im * std::sin(angle));
    }
    if (n % 2 == 0) sum += (j % 2 == 0 ? 1 : -1) * static_cast<double>(spectrum[n / 2].re);
    out[j] = sum;
  }
  return out;
}

double l2_norm(const std::vector<double>& v) {
  double sum = 0;
  for (double e : v) sum += e * e;
  return std::sqrt(sum);
}

struct WorstErrors {
  double forward = 0, inverse = 0, round_trip = 0;
  uint32_t forward_n = 0, inverse_n = 0, round_trip_n = 0;
};
WorstErrors worst[RealFftTestAccess::kAlgorithms + 1];

// The larger of `so_far` and `error`, a NaN winning and staying: std::fmax would drop a NaN
// error, so a transform writing NaN would pass. (GCC 12 for aarch64 also stops with an internal
// compiler error vectorising std::fmax reductions over float data at -O3.)
double worse(double so_far, double error) {
  return std::isnan(error) || error > so_far ? error : so_far;
}

void note(double error, uint32_t n, double* worst_error, uint32_t* worst_n) {
  if (error > *worst_error) {
    *worst_error = error;
    *worst_n = n;
  }
}

// Checks one length with one algorithm; records the worst relative errors seen.
void check_length(uint32_t n, int algorithm) {
  INFO("n = " << n << ", algorithm "
              << (algorithm == kUseChoice ? "chosen" : kAlgorithmNames[algorithm]));
  Plan plan(n, algorithm);
  REQUIRE(plan.status.ok());
  REQUIRE(plan.fft.length() == n);
  RealFft& fft = plan.fft;
  const uint32_t bins = n / 2 + 1;
  WorstErrors& w = worst[algorithm == kUseChoice ? RealFftTestAccess::kAlgorithms : algorithm];

  // Forward against the naive DFT; the output buffer has canaries behind it.
  const std::vector<float> x = random_signal(n, 1000 + n);
  const std::vector<float> x_copy = x;
  std::vector<ComplexFloat> spectrum(bins + 4, ComplexFloat{-7.0f, -7.0f});
  fft.forward(x.data(), spectrum.data());
  REQUIRE(x == x_copy);
  for (uint32_t k = bins; k < bins + 4; ++k)
    REQUIRE((spectrum[k].re == -7.0f && spectrum[k].im == -7.0f));
  REQUIRE(spectrum[0].im == 0.0f);
  if (n % 2 == 0) REQUIRE(spectrum[n / 2].im == 0.0f);
  const std::vector<ComplexDouble> reference = naive_rfft(x);
  double signal_norm = 0;
  for (float v : x) signal_norm += double{v} * v;
  signal_norm = std::sqrt(signal_norm);
  double error = 0;
  for (uint32_t k = 0; k < bins; ++k) {
    error = worse(error,
                  std::hypot(spectrum[k].re - reference[k].re, spectrum[k].im - reference[k].im));
  }
  error /= signal_norm;
  note(error, n, &w.forward, &w.forward_n);
  CHECK(error <= kTolerance);

  // Round trip: inverse(forward(x)) = n x.
  std::vector<float> back(n + 4, -7.0f);
  fft.inverse(spectrum.data(), back.data());
  for (uint32_t j = n; j < n + 4; ++j) REQUIRE(back[j] == -7.0f);
  error = 0;
  for (uint32_t j = 0; j < n; ++j)
    error = worse(error, std::fabs(back[j] - static_cast<double>(n) * x[j]));
  error /= n * signal_norm;
  note(error, n, &w.round_trip, &w.round_trip_n);
  CHECK(error <= kTolerance);

  // Inverse of an arbitrary spectrum against the naive c2r; garbage in the ignored parts.
  const std::vector<float> parts = random_signal(2 * bins, 5000 + n);
  std::vector<ComplexFloat> input(bins);
  for (uint32_t k = 0; k < bins; ++k) input[k] = ComplexFloat{parts[2 * k], parts[2 * k + 1]};
  input[0].im = 0;
  if (n % 2 == 0) input[n / 2].im = 0;
  std::vector<float> clean(n);
  fft.inverse(input.data(), clean.data());
  input[0].im = 1234.5f;
  if (n % 2 == 0) input[n / 2].im = -9876.25f;
  const std::vector<ComplexFloat> input_copy = input;
  std::vector<float> out(n + 4, -7.0f);
  fft.inverse(input.data(), out.data());
  REQUIRE(std::memcmp(input.data(), input_copy.data(), bins * sizeof(ComplexFloat)) == 0);
  REQUIRE(std::memcmp(out.data(), clean.data(), n * sizeof(float)) == 0);  // bit-identical
  for (uint32_t j = n; j < n + 4; ++j) REQUIRE(out[j] == -7.0f);
  const std::vector<double> expected = naive_c2r(input, n);
  error = 0;
  for (uint32_t j = 0; j < n; ++j) error = worse(error, std::fabs(out[j] - expected[j]));
  error /= l2_norm(expected);
  note(error, n, &w.inverse, &w.inverse_n);
  CHECK(error <= kTolerance);

  // Every call gives the same bits, whatever ran in between: no state carries over.
  for (int repeat = 0; repeat < 3; ++repeat) {
    const std::vector<float> other = random_signal(n, 77 + repeat);
    std::vector<ComplexFloat> scratch_spectrum(bins);
    fft.forward(other.data(), scratch_spectrum.data());
    std::vector<ComplexFloat> again(bins);
    fft.forward(x.data(), again.data());
    REQUIRE(std::memcmp(again.data(), spectrum.data(), bins * sizeof(ComplexFloat)) == 0);
    std::vector<float> scratch_out(n);
    fft.inverse(scratch_spectrum.data(), scratch_out.data());
    std::vector<float> out_again(n);
    fft.inverse(input.data(), out_again.data());
    REQUIRE(std::memcmp(out_again.data(), clean.data(), n * sizeof(float)) == 0);
  }
  REQUIRE(plan.memory.guard_intact());
}

std::vector<uint32_t> test_lengths() {
  std::vector<uint32_t> lengths;
  for (uint32_t n = 1; n <= 64; ++n) lengths.push_back(n);
  for (uint32_t n : {96u, 100u, 128u, 174u, 255u, 256u, 348u, 349u, 500u, 512u}) {
    lengths.push_back(n);
  }
  return lengths;
}

}  // namespace

TEST_CASE("RealFft matches a naive DFT for the algorithm init chooses", "[real_fft]") {
  for (uint32_t n : test_lengths()) check_length(n, kUseChoice);
  const WorstErrors& w = worst[RealFftTestAccess::kAlgorithms];
  WARN("worst relative error, chosen algorithm: forward "
       << w.forward << " (n=" << w.forward_n << "), inverse " << w.inverse << " (n=" << w.inverse_n
       << "), round trip " << w.round_trip << " (n=" << w.round_trip_n << ")");
}

TEST_CASE("Every RealFft algorithm matches a naive DFT on every length it supports", "[real_fft]") {
  for (int algorithm = 0; algorithm < RealFftTestAccess::kAlgorithms; ++algorithm) {
    int covered = 0;
    for (uint32_t n : test_lengths()) {
      if (!Access::supports(algorithm, n)) continue;
      check_length(n, algorithm);
      ++covered;
    }
    CHECK(covered > 0);
    const WorstErrors& w = worst[algorithm];
    WARN("worst relative error, " << kAlgorithmNames[algorithm] << " (" << covered
                                  << " lengths): forward " << w.forward << " (n=" << w.forward_n
                                  << "), inverse " << w.inverse << " (n=" << w.inverse_n
                                  << "), round trip " << w.round_trip << " (n=" << w.round_trip_n
                                  << ")");
  }
}

TEST_CASE("RealFft never allocates in init, forward or inverse", "[real_fft]") {
  for (uint32_t n : {7u, 17u, 29u, 34u, 348u, 10u, 16u, 64u, 1u, 2u, 45u, 349u, 512u}) {
    for (int algorithm = kUseChoice; algorithm < RealFftTestAccess::kAlgorithms; ++algorithm) {
      if (algorithm != kUseChoice && !Access::supports(algorithm, n)) continue;
      INFO("n = " << n << ", algorithm " << algorithm);
      const std::vector<float> x = random_signal(n, n);
      std::vector<ComplexFloat> spectrum(n / 2 + 1);
      std::vector<float> out(n);
      const size_t bytes = algorithm == kUseChoice ? RealFft::required_bytes(n)
                                                   : Access::required_bytes(algorithm, n);
      GuardedBuffer memory(bytes);
      RealFft fft;
      testing::AllocationCounter counter;
      const Status status = algorithm == kUseChoice
                                ? fft.init(n, memory.span())
                                : Access::init(fft, algorithm, n, memory.span());
      for (int step = 0; step < 10; ++step) {
        fft.forward(x.data(), spectrum.data());
        fft.inverse(spectrum.data(), out.data());
      }
      const size_t allocations = counter.stop();
      REQUIRE(status.ok());
      REQUIRE(allocations == 0);
    }
  }
}

// The allocation test above is only meaningful if the counter sees KISS FFT's internal mallocs:
// its generic butterfly (prime factor 7) and its in-place path must both be counted.
TEST_CASE("The allocation counter catches KISS FFT's internal mallocs", "[real_fft]") {
  for (int length : {7, 8}) {
    size_t bytes = 0;
    kiss_fft_alloc(length, 0, nullptr, &bytes);
    std::vector<uint64_t> plan_memory(bytes / 8 + 1);
    kiss_fft_cfg plan = kiss_fft_alloc(length, 0, plan_memory.data(), &bytes);
    REQUIRE(plan != nullptr);
    std::vector<kiss_fft_cpx> a(static_cast<size_t>(length), kiss_fft_cpx{1.0f, 0.0f});
    std::vector<kiss_fft_cpx> b(static_cast<size_t>(length));

    testing::AllocationCounter out_of_place;
    kiss_fft(plan, a.data(), b.data());
    const size_t out_of_place_count = out_of_place.stop();
    testing::AllocationCounter in_place;
    kiss_fft(plan, a.data(), a.data());
    const size_t in_place_count = in_place.stop();

    INFO("length " << length);
    if (length == 7) {
      CHECK(out_of_place_count > 0);  // generic butterfly
    } else {
      CHECK(out_of_place_count == 0);  // radix 4 and 2 only
    }
    CHECK(in_place_count > 0);
  }
}

TEST_CASE("RealFft init rejects bad memory and lengths cleanly", "[real_fft]") {
  for (uint32_t n : {1u, 2u, 7u, 16u, 34u, 349u, 512u}) {
    INFO("n = " << n);
    const size_t bytes = RealFft::required_bytes(n);
    REQUIRE(bytes > 0);
    GuardedBuffer memory(bytes + 16);
    RealFft fft;

    Status status = fft.init(n, MutableByteSpan(memory.data(), bytes - 1));
    CHECK(status.code == ErrorCode::kArenaTooSmall);
    CHECK(fft.length() == 0);
    status = fft.init(n, MutableByteSpan(memory.data(), 0));
    CHECK(status.code == ErrorCode::kArenaTooSmall);
    status = fft.init(n, MutableByteSpan(nullptr, 0));
    CHECK(status.code == ErrorCode::kArenaTooSmall);
    status = fft.init(n, MutableByteSpan(memory.data() + 4, bytes));
    CHECK(status.code == ErrorCode::kArenaMisaligned);
    CHECK(fft.length() == 0);

    status = fft.init(n, MutableByteSpan(memory.data(), bytes));
    CHECK(status.ok());
    CHECK(fft.length() == n);
    // A failed re-init leaves the object unusable rather than half-built.
    status = fft.init(n, MutableByteSpan(memory.data(), bytes - 1));
    CHECK(!status.ok());
    CHECK(fft.length() == 0);
  }
  RealFft fft;
  GuardedBuffer memory(1024);
  CHECK(RealFft::required_bytes(0) == 0);
  CHECK(fft.init(0, memory.span()).code == ErrorCode::kFftUnsupported);
  CHECK(RealFft::required_bytes(0xFFFFFFFFu) == 0);
  CHECK(fft.init(0xFFFFFFFFu, memory.span()).code == ErrorCode::kFftUnsupported);
}

}  // namespace flipnet

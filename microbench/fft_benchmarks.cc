// RealFft, the transform behind the 2-D filter, at the benchmark models' obs_dim and a few others:
// forward (n/2+1 bins) and the c2r inverse. The length picks the algorithm (KISS FFT for
// {2,3,5}-smooth lengths, Bluestein for 17 and 348 = 4*3*29), so the cost is not n log n alone.
// Checked once against the exporter's double direct DFT.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "microbench/bench_check.h"
#include "microbench/benchmark_models.h"
#include "runtime/real_fft.h"
#include "tools/common/aligned_bytes.h"
#include "tools/export/dft.h"

namespace flipnet::microbench {
namespace {

struct Transform {
  explicit Transform(uint32_t n) : memory(RealFft::required_bytes(n)) {
    ok = RealFft::required_bytes(n) > 0 && fft.init(n, memory.mutable_span()).ok();
  }
  tools::AlignedBytes memory;
  RealFft fft;
  bool ok = false;
};

// Bins as doubles, re and im interleaved, for worst_error.
std::vector<double> flatten(const std::vector<tools::Complex>& bins) {
  std::vector<double> flat;
  for (const auto& c : bins) flat.push_back(c.real()), flat.push_back(c.imag());
  return flat;
}

void BM_RealFftForward(benchmark::State& state) {
  const auto n = static_cast<uint32_t>(state.range(0));
  Transform t(n);
  if (!verified(state, t.ok, "RealFft init")) return;
  const std::vector<float> in = random_rows(1, n, n);
  std::vector<ComplexFloat> out(n / 2 + 1);
  t.fft.forward(in.data(), out.data());
  const std::vector<double> expected =
      flatten(tools::rfft_direct(std::vector<double>(in.begin(), in.end())));
  // Relative to the signal's size: a bin sums n values.
  const float* got = &out[0].re;
  double worst = 0.0;
  for (size_t i = 0; i < expected.size(); ++i)
    worst = std::fmax(worst, std::fabs(got[i] - expected[i]) / std::sqrt(static_cast<double>(n)));
  if (!within_tolerance(state, worst, "forward FFT")) return;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.data());
    t.fft.forward(in.data(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}

void BM_RealFftInverse(benchmark::State& state) {
  const auto n = static_cast<uint32_t>(state.range(0));
  Transform t(n);
  if (!verified(state, t.ok, "RealFft init")) return;
  const std::vector<float> parts = random_rows(1, 2 * (n / 2 + 1), n + 1);
  std::vector<ComplexFloat> in(n / 2 + 1);
  std::vector<tools::Complex> bins(n / 2 + 1);
  for (size_t k = 0; k < in.size(); ++k) {
    in[k] = {parts[2 * k], parts[2 * k + 1]};
    bins[k] = {parts[2 * k], parts[2 * k + 1]};
  }
  std::vector<float> out(n);
  t.fft.inverse(in.data(), out.data());
  const std::vector<double> expected = tools::c2r_direct(bins, n);
  double worst = 0.0;
  for (uint32_t i = 0; i < n; ++i)
    worst = std::fmax(worst, std::fabs(out[i] - expected[i]) / std::sqrt(static_cast<double>(n)));
  if (!within_tolerance(state, worst, "inverse FFT")) return;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.data());
    t.fft.inverse(in.data(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}

void lengths(benchmark::internal::Benchmark* b) {
  b->ArgName("n");
  for (int n : {10, 16, 17, 64, 128, 256, 348}) b->Arg(n);
}

BENCHMARK(BM_RealFftForward)->Apply(lengths);
BENCHMARK(BM_RealFftInverse)->Apply(lengths);

}  // namespace
}  // namespace flipnet::microbench

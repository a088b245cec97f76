// The 2-D filter four ways, over obs_dim and obs_len: the runtime's incremental SpectralWindow
// (one FFT pair and L*(D/2+1) complex multiply-adds a step), the full rfft2/irfft2 recompute a
// naive implementation pays, the exact fold into a D x (L*D) matrix, and the runtime's folded
// 1-D filter (TemporalWindow, L*D multiply-adds: a different, per-feature filter, the cheapest a
// window can have). Each is checked once against the exporter's double direct-DFT reference.
#include <benchmark/benchmark.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "microbench/arena_backed.h"
#include "microbench/bench_check.h"
#include "microbench/benchmark_models.h"
#include "microbench/folded_filter.h"
#include "microbench/full_recompute_filter.h"
#include "microbench/stream_window.h"
#include "runtime/spectral_window.h"
#include "runtime/temporal_window.h"
#include "tools/export/reference_policy.h"

namespace flipnet::microbench {
namespace {

constexpr uint32_t kRows = 64;  // distinct observations cycled through the timed loop

BuiltModel& filter_model(uint32_t d, uint32_t l, blob::FilterKind kind) {
  const bool two_d = kind == blob::FilterKind::kSpectral2d;
  const std::string key = std::string(two_d ? "filter2d" : "filter1d") + "_D" + std::to_string(d) +
                          "_L" + std::to_string(l);
  return built_model(key, [=] { return flipnet_spec({d, l, {}, 1, kind}, 1000 * d + l); });
}

// Feeds obs_len + 3 rows to `push`; returns row 0 of the filtered window they make, from the
// exporter's reference (full rfft2/irfft2 or rfft/irfft by direct DFT in double, on K).
std::vector<double> feed_and_reference(const tools::ModelSpec& spec, const std::vector<float>& rows,
                                       const std::function<void(const float*)>& push) {
  StreamWindow window(spec.obs_len, spec.obs_dim);
  for (uint32_t i = 0; i < spec.obs_len + 3; ++i) {
    const float* row = rows.data() + size_t{i % kRows} * spec.obs_dim;
    window.push(row);
    push(row);
  }
  return tools::reference_filter(spec, window.as_double());
}

template <typename Step>
void time_steps(benchmark::State& state, const std::vector<float>& rows, uint32_t d, Step step) {
  size_t r = 0;
  for (auto _ : state) {
    step(rows.data() + r * d);
    benchmark::ClobberMemory();
    r = r + 1 == kRows ? 0 : r + 1;
  }
}

void BM_Filter2dIncremental(benchmark::State& state) {
  const auto d = static_cast<uint32_t>(state.range(0)), l = static_cast<uint32_t>(state.range(1));
  BuiltModel& m = filter_model(d, l, blob::FilterKind::kSpectral2d);
  if (!verified(state, m.error.empty(), m.error)) return;
  SpectralWindow window;
  std::unique_ptr<tools::AlignedBytes> memory;
  if (!verified(state, init_in_own_arena(window, m.opened.model(), memory), "SpectralWindow init"))
    return;
  const std::vector<float> rows = random_rows(kRows, d, 1);
  std::vector<float> out(d);
  const auto expected = feed_and_reference(m.spec, rows, [&](const float* r) { window.push(r); });
  window.filtered_row(out.data());
  if (!within_tolerance(state, worst_error(out.data(), expected.data(), d), "incremental filter"))
    return;
  time_steps(state, rows, d, [&](const float* row) {
    window.push(row);
    window.filtered_row(out.data());
    benchmark::DoNotOptimize(out.data());
  });
}

void BM_Filter2dFullRecompute(benchmark::State& state) {
  const auto d = static_cast<uint32_t>(state.range(0)), l = static_cast<uint32_t>(state.range(1));
  const tools::ModelSpec& spec = filter_model(d, l, blob::FilterKind::kSpectral2d).spec;
  FullRecomputeFilter filter(spec.kernel, l, d);
  if (!verified(state, filter.ok(), "full recompute FFT plans")) return;
  StreamWindow window(l, d);
  const std::vector<float> rows = random_rows(kRows, d, 1);
  std::vector<float> out(d);
  const auto expected = feed_and_reference(spec, rows, [&](const float* r) { window.push(r); });
  filter.apply(window.data(), out.data());
  if (!within_tolerance(state, worst_error(out.data(), expected.data(), d), "full recompute"))
    return;
  time_steps(state, rows, d, [&](const float* row) {
    window.push(row);
    filter.apply(window.data(), out.data());
    benchmark::DoNotOptimize(out.data());
  });
}

void BM_Filter2dFoldedMatrix(benchmark::State& state) {
  const auto d = static_cast<uint32_t>(state.range(0)), l = static_cast<uint32_t>(state.range(1));
  const tools::ModelSpec& spec = filter_model(d, l, blob::FilterKind::kSpectral2d).spec;
  const FoldedFilter filter(spec.kernel, l, d);
  StreamWindow window(l, d);
  const std::vector<float> rows = random_rows(kRows, d, 1);
  std::vector<float> out(d);
  const auto expected = feed_and_reference(spec, rows, [&](const float* r) { window.push(r); });
  filter.apply(window.data(), out.data());
  if (!within_tolerance(state, worst_error(out.data(), expected.data(), d), "folded matrix"))
    return;
  time_steps(state, rows, d, [&](const float* row) {
    window.push(row);
    filter.apply(window.data(), out.data());
    benchmark::DoNotOptimize(out.data());
  });
}

void BM_Filter1dFoldedFir(benchmark::State& state) {
  const auto d = static_cast<uint32_t>(state.range(0)), l = static_cast<uint32_t>(state.range(1));
  BuiltModel& m = filter_model(d, l, blob::FilterKind::kTemporalFir);
  if (!verified(state, m.error.empty(), m.error)) return;
  TemporalWindow window;
  std::unique_ptr<tools::AlignedBytes> memory;
  if (!verified(state, init_in_own_arena(window, m.opened.model(), memory), "TemporalWindow init"))
    return;
  const std::vector<float> rows = random_rows(kRows, d, 1);
  std::vector<float> out(d);
  const auto expected = feed_and_reference(m.spec, rows, [&](const float* r) { window.push(r); });
  window.filtered_row(out.data());
  if (!within_tolerance(state, worst_error(out.data(), expected.data(), d), "1-D FIR")) return;
  time_steps(state, rows, d, [&](const float* row) {
    window.push(row);
    window.filtered_row(out.data());
    benchmark::DoNotOptimize(out.data());
  });
}

// The benchmark models' shapes, obs_len 4..128 at obs_dim 17, obs_dim 4..128 at obs_len 16.
void filter_shapes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"obs_dim", "obs_len"});
  b->Args({10, 10})->Args({17, 16})->Args({348, 8});
  for (int l : {4, 8, 32, 64, 128}) b->Args({17, l});
  for (int d : {4, 8, 16, 32, 64, 128}) b->Args({d, 16});
}

BENCHMARK(BM_Filter2dIncremental)->Apply(filter_shapes);
BENCHMARK(BM_Filter2dFullRecompute)->Apply(filter_shapes);
BENCHMARK(BM_Filter2dFoldedMatrix)->Apply(filter_shapes);
BENCHMARK(BM_Filter1dFoldedFir)->Apply(filter_shapes);

}  // namespace
}  // namespace flipnet::microbench

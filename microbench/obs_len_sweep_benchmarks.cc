// The whole step against obs_len (4..128) at the cheetah shape: obs_dim 17, hidden 256, 256 GELU,
// action 6, tanh, 2-D filter, random weights. The runtime's step should grow linearly in obs_len
// (only the L*(D/2+1) complex multiply-adds depend on it); BM_FullRecomputeStepObsLen is the same
// step with the filter recomputed in full. run_reporter.h fits both to obs_len after the run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "microbench/bench_check.h"
#include "microbench/benchmark_models.h"
#include "microbench/full_recompute_step.h"

namespace flipnet::microbench {
namespace {

constexpr uint32_t kObsDim = 17, kActionDim = 6, kRows = 64;

BuiltModel& sweep_model(uint32_t obs_len) {
  return built_model("sweep_L" + std::to_string(obs_len), [=] {
    return flipnet_spec({kObsDim, obs_len, {256, 256}, kActionDim}, 17000 + obs_len);
  });
}

void set_counters(benchmark::State& state, uint32_t obs_len) {
  state.counters["obs_len"] = obs_len;
  state.counters["complex_madds"] = obs_len * (kObsDim / 2 + 1);
}

void BM_PolicyStepObsLen(benchmark::State& state) {
  const auto obs_len = static_cast<uint32_t>(state.range(0));
  BuiltModel& m = sweep_model(obs_len);  // its self-test checked it against the double reference
  if (!verified(state, m.error.empty(), m.error)) return;
  Policy& policy = m.opened.policy();
  const std::vector<float> rows = random_rows(kRows, kObsDim, 3);
  std::vector<float> action(kActionDim);
  policy.reset();
  uint32_t r = 0, failures = 0;
  for (auto _ : state) {
    failures +=
        policy.step({rows.data() + size_t{r} * kObsDim, kObsDim}, {action.data(), kActionDim}).ok()
            ? 0
            : 1;
    benchmark::DoNotOptimize(action.data());
    benchmark::ClobberMemory();
    r = r + 1 == kRows ? 0 : r + 1;
  }
  verified(state, failures == 0 && finite_and_nonzero(action.data(), kActionDim), "every step");
  set_counters(state, obs_len);
}

void BM_FullRecomputeStepObsLen(benchmark::State& state) {
  const auto obs_len = static_cast<uint32_t>(state.range(0));
  BuiltModel& m = sweep_model(obs_len);
  if (!verified(state, m.error.empty(), m.error)) return;
  FullRecomputeStep naive(m.spec, m.opened.model());
  if (!verified(state, naive.ok(), "full recompute step supports the model")) return;
  const std::vector<float> rows = random_rows(kRows, kObsDim, 3);
  std::vector<float> action(kActionDim), expected(kActionDim);
  // The same stream through both, past a full window: the same actions, so the same computation.
  Policy& policy = m.opened.policy();
  policy.reset();
  double worst = 0.0;
  for (uint32_t t = 0; t < obs_len + 3; ++t) {
    const float* obs = rows.data() + size_t{t % kRows} * kObsDim;
    naive.step(obs, action.data());
    if (!verified(state, policy.step({obs, kObsDim}, {expected.data(), kActionDim}).ok(), "step"))
      return;
    worst = std::max(worst, worst_error(action.data(), expected.data(), kActionDim));
  }
  if (!within_tolerance(state, worst, "full recompute against Policy::step")) return;
  uint32_t r = 0;
  for (auto _ : state) {
    naive.step(rows.data() + size_t{r} * kObsDim, action.data());
    benchmark::DoNotOptimize(action.data());
    benchmark::ClobberMemory();
    r = r + 1 == kRows ? 0 : r + 1;
  }
  set_counters(state, obs_len);
}

void sweep(benchmark::internal::Benchmark* b) {
  b->ArgName("obs_len")->RangeMultiplier(2)->Range(4, 128)->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_PolicyStepObsLen)->Apply(sweep);
BENCHMARK(BM_FullRecomputeStepObsLen)->Apply(sweep);

}  // namespace
}  // namespace flipnet::microbench

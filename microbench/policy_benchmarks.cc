// The whole Policy::step of the committed benchmark models (models/benchmark, the table of
// docs/performance.md), loaded as the product tools load them, on their recorded observation
// stream cycled.
// Checked once: self-test, then the recorded stream against PyTorch's float64 actions.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "microbench/bench_check.h"
#include "microbench/benchmark_models.h"

namespace flipnet::microbench {
namespace {

void BM_PolicyStep(benchmark::State& state, const char* name) {
  RecordedModel& r = recorded_model(name);
  if (!verified(state, r.error.empty(), r.error)) return;
  const Model& m = r.loaded.model();
  Policy& policy = r.loaded.policy();
  std::vector<float> action(m.action_dim);
  uint32_t t = 0, failures = 0;
  for (auto _ : state) {
    const float* obs = r.observations.data() + size_t{t} * m.obs_dim;
    failures += policy.step({obs, m.obs_dim}, {action.data(), action.size()}).ok() ? 0 : 1;
    benchmark::DoNotOptimize(action.data());
    benchmark::ClobberMemory();
    t = t + 1 == r.steps ? 0 : t + 1;
  }
  verified(state, failures == 0 && finite_and_nonzero(action.data(), action.size()),
           "every step succeeds");
  state.counters["obs_dim"] = m.obs_dim;
  state.counters["obs_len"] = m.obs_len;
}

BENCHMARK_CAPTURE(BM_PolicyStep, small, "small");
BENCHMARK_CAPTURE(BM_PolicyStep, cheetah, "cheetah");
BENCHMARK_CAPTURE(BM_PolicyStep, humanoid, "humanoid");

}  // namespace
}  // namespace flipnet::microbench

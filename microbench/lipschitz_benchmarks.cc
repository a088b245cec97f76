// LipsNet's head, LipschitzHead::evaluate: f's forward pass, its Jacobian built in reverse mode
// (one vector-Jacobian product per action through every layer), its Frobenius norm and K, for a
// global K and a local K network, at the cheetah-sized shape (17 -> 256 -> 256 -> 6).
// BM_LipsNetForwardOnly runs only f's layers, so the difference is the Jacobian's cost. Checked
// once against the exporter's double reference (forward-mode Jacobian).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "microbench/arena_backed.h"
#include "microbench/bench_check.h"
#include "microbench/benchmark_models.h"
#include "runtime/lipschitz_head.h"
#include "runtime/mlp.h"
#include "tools/export/reference_policy.h"

namespace flipnet::microbench {
namespace {

constexpr uint32_t kObsDim = 17, kActionDim = 6, kRows = 64;

BuiltModel& lipsnet_model(blob::LipschitzK k) {
  const bool global = k == blob::LipschitzK::kGlobal;
  return built_model(global ? "lipsnet_global" : "lipsnet_local", [=] {
    return lipsnet_spec(kObsDim, {256, 256}, kActionDim, k, global ? 61 : 62);
  });
}

void BM_LipsNetJacobian(benchmark::State& state, blob::LipschitzK k) {
  BuiltModel& m = lipsnet_model(k);
  if (!verified(state, m.error.empty(), m.error)) return;
  LipschitzHead head;
  std::unique_ptr<tools::AlignedBytes> memory;
  if (!verified(state, init_in_own_arena(head, m.opened.model(), memory), "LipschitzHead init"))
    return;
  const std::vector<float> rows = random_rows(kRows, kObsDim, 6);
  std::vector<float> out(kActionDim);
  head.evaluate(rows.data(), out.data());
  const std::vector<double> expected =
      tools::reference_head(m.spec, std::vector<double>(rows.begin(), rows.begin() + kObsDim));
  if (!within_tolerance(state, worst_error(out.data(), expected.data(), kActionDim), "LipsNet"))
    return;
  size_t r = 0;
  for (auto _ : state) {
    head.evaluate(rows.data() + r * kObsDim, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    r = r + 1 == kRows ? 0 : r + 1;
  }
}

void BM_LipsNetForwardOnly(benchmark::State& state) {
  BuiltModel& m = lipsnet_model(blob::LipschitzK::kGlobal);
  if (!verified(state, m.error.empty(), m.error)) return;
  const Model& model = m.opened.model();
  const std::vector<float> rows = random_rows(kRows, kObsDim, 6);
  std::vector<float> ping(model.widest_layer()), pong(model.widest_layer());
  const float* y =
      run_mlp(model.policy_layers, model.policy_layer_count, rows.data(), ping.data(), pong.data());
  const tools::MlpResult expected = tools::reference_mlp(
      m.spec.policy, std::vector<double>(rows.begin(), rows.begin() + kObsDim), false);
  if (!within_tolerance(state, worst_error(y, expected.output.data(), kActionDim), "f forward"))
    return;
  size_t r = 0;
  for (auto _ : state) {
    y = run_mlp(model.policy_layers, model.policy_layer_count, rows.data() + r * kObsDim,
                ping.data(), pong.data());
    benchmark::DoNotOptimize(y);
    benchmark::ClobberMemory();
    r = r + 1 == kRows ? 0 : r + 1;
  }
}

BENCHMARK_CAPTURE(BM_LipsNetJacobian, global_k, blob::LipschitzK::kGlobal);
BENCHMARK_CAPTURE(BM_LipsNetJacobian, local_k, blob::LipschitzK::kLocal);
BENCHMARK(BM_LipsNetForwardOnly);

}  // namespace
}  // namespace flipnet::microbench

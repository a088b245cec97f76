// DenseLayer::forward for the benchmark models' layer shapes, on a layer as prepare_model sets it
// up (weights in the blob, the kernels it picks for this CPU), with the identity activation so
// the figure is the affine product alone (activations: activation_benchmarks.cc).
// items_per_second counts multiply-adds. Checked once against a double product.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "microbench/bench_check.h"
#include "microbench/benchmark_models.h"
#include "runtime/dense_layer.h"

namespace flipnet::microbench {
namespace {

void BM_DenseForward(benchmark::State& state) {
  const auto inputs = static_cast<uint32_t>(state.range(0));
  const auto outputs = static_cast<uint32_t>(state.range(1));
  BuiltModel& m = built_model("dense_" + std::to_string(inputs) + "x" + std::to_string(outputs),
                              [=] { return single_layer_spec(inputs, outputs, inputs + outputs); });
  if (!verified(state, m.error.empty(), m.error)) return;
  const DenseLayer& layer = m.opened.model().policy_layers[0];
  const tools::DenseSpec& spec = m.spec.policy[0];
  const std::vector<float> in = random_rows(1, inputs, inputs);
  std::vector<float> out(outputs);
  const std::vector<double> expected =
      affine_in_double(spec.weight, spec.bias, outputs, inputs, in);
  layer.forward(in.data(), out.data());
  if (!within_tolerance(state, worst_error(out.data(), expected.data(), outputs), "dense layer"))
    return;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.data());
    layer.forward(in.data(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * int64_t{inputs} * outputs);
}

BENCHMARK(BM_DenseForward)
    ->ArgNames({"in", "out"})
    ->Args({10, 256})
    ->Args({17, 256})
    ->Args({348, 256})
    ->Args({256, 256})
    ->Args({256, 2})
    ->Args({256, 6})
    ->Args({256, 17});

}  // namespace
}  // namespace flipnet::microbench

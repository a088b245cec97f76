// apply_activation and activation_slope for every blob::Activation over 256 values (a hidden
// layer's width), inputs spread over [-4, 4]. apply_activation works in place, so each iteration
// first restores the input: BM_ActivationInputCopy is that copy alone, to subtract. Checked once
// against the exporter's double definitions.
#include <benchmark/benchmark.h>

#include <cstring>
#include <random>
#include <vector>

#include "microbench/bench_check.h"
#include "runtime/activation.h"
#include "tools/export/activation_math.h"

namespace flipnet::microbench {
namespace {

constexpr uint32_t kWidth = 256;

std::vector<float> pre_activations() {
  std::mt19937 rng(256);
  std::uniform_real_distribution<float> uniform(-4.0f, 4.0f);
  std::vector<float> values(kWidth);
  for (float& v : values) v = uniform(rng);
  return values;
}

blob::Activation activation_of(benchmark::State& state) {
  const auto a = static_cast<blob::Activation>(state.range(0));
  state.SetLabel(activation_name(a));
  return a;
}

void BM_Activation(benchmark::State& state) {
  const blob::Activation a = activation_of(state);
  const std::vector<float> pre = pre_activations();
  std::vector<float> values(pre);
  std::vector<double> expected(kWidth);
  for (uint32_t i = 0; i < kWidth; ++i) expected[i] = tools::activate(a, double{pre[i]});
  apply_activation(a, values.data(), kWidth);
  if (!within_tolerance(state, worst_error(values.data(), expected.data(), kWidth), "activation"))
    return;
  for (auto _ : state) {
    std::memcpy(values.data(), pre.data(), kWidth * sizeof(float));
    apply_activation(a, values.data(), kWidth);
    benchmark::DoNotOptimize(values.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kWidth);
}

void BM_ActivationSlope(benchmark::State& state) {
  const blob::Activation a = activation_of(state);
  const std::vector<float> pre = pre_activations();
  std::vector<float> post(pre), slope(kWidth);
  std::vector<double> expected(kWidth);
  apply_activation(a, post.data(), kWidth);
  for (uint32_t i = 0; i < kWidth; ++i) {
    expected[i] = tools::activation_derivative(a, double{pre[i]});
  }
  activation_slope(a, pre.data(), post.data(), slope.data(), kWidth);
  if (!within_tolerance(state, worst_error(slope.data(), expected.data(), kWidth), "slope")) return;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pre.data());
    activation_slope(a, pre.data(), post.data(), slope.data(), kWidth);
    benchmark::DoNotOptimize(slope.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kWidth);
}

void BM_ActivationInputCopy(benchmark::State& state) {
  const std::vector<float> pre = pre_activations();
  std::vector<float> values(kWidth);
  for (auto _ : state) {
    std::memcpy(values.data(), pre.data(), kWidth * sizeof(float));
    benchmark::DoNotOptimize(values.data());
    benchmark::ClobberMemory();
  }
  verified(state, values == pre, "copy");
}

BENCHMARK(BM_Activation)->ArgName("activation")->DenseRange(0, blob::kActivationCount - 1);
BENCHMARK(BM_ActivationSlope)->ArgName("activation")->DenseRange(0, blob::kActivationCount - 1);
BENCHMARK(BM_ActivationInputCopy);

}  // namespace
}  // namespace flipnet::microbench

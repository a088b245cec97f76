// The step's dense product as Policy runs it (PackedLayer, panel-packed weights in an arena),
// once per kernel set this CPU runs, with bytes_per_second = the weight bytes streamed: 32 x 256
// stays in L1, 256 x 256 and 350 x 256 come from L2 every step (docs/performance.md). Checked
// once against a double product.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "microbench/bench_check.h"
#include "microbench/benchmark_models.h"
#include "runtime/arena.h"
#include "runtime/kernels/kernel_set.h"
#include "runtime/packed_layer.h"

namespace flipnet::microbench {
namespace {

const kernels::KernelSet* kernel_set(int64_t index) {
  const kernels::KernelSet* sets[8];
  const uint32_t count = kernels::available_kernel_sets(sets, 8);
  return index < int64_t{count} ? sets[index] : nullptr;
}

void BM_PackedLayer(benchmark::State& state) {
  const auto inputs = static_cast<uint32_t>(state.range(0));
  const auto outputs = static_cast<uint32_t>(state.range(1));
  const kernels::KernelSet* set = kernel_set(state.range(2));
  if (set == nullptr) {
    state.SkipWithError("this CPU does not run that kernel set");
    return;
  }
  state.SetLabel(set->name);
  const std::vector<float> weight = random_rows(outputs, inputs, inputs * 31 + outputs);
  const std::vector<float> bias = random_rows(1, outputs, outputs);
  PackedLayer layer;
  Arena measure = Arena::measuring();
  layer.init(outputs, inputs, blob::Activation::kIdentity, *set, measure);
  std::vector<uint8_t> memory(measure.used() + Arena::kAlignment);
  void* base = memory.data();
  size_t space = memory.size();
  Arena arena(MutableByteSpan(static_cast<uint8_t*>(std::align(16, measure.used(), base, space)),
                              measure.used()));
  layer.init(outputs, inputs, blob::Activation::kIdentity, *set, arena);
  for (uint32_t r = 0; r < outputs; ++r) layer.set_row(r, &weight[size_t{r} * inputs], bias[r]);
  std::vector<float> in(inputs, 0.0f);
  const std::vector<float> x = random_rows(1, inputs, inputs + 1);
  std::memcpy(in.data(), x.data(), inputs * sizeof(float));
  std::vector<float> out(layer.padded_rows());
  const std::vector<double> expected = affine_in_double(weight, bias, outputs, inputs, x);
  layer.forward(in.data(), out.data());
  if (!within_tolerance(state, worst_error(out.data(), expected.data(), outputs), "packed layer"))
    return;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.data());
    layer.forward(in.data(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * int64_t{layer.padded_rows()} * inputs *
                          int64_t{sizeof(float)});
}

// Only the sets this CPU runs: 0 is the portable one, then AVX2 and AVX-512 where present.
void packed_shapes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"in", "out", "kernels"});
  const kernels::KernelSet* sets[8];
  const int64_t count = kernels::available_kernel_sets(sets, 8);
  for (int64_t set = 0; set < count; ++set) {
    b->Args({256, 256, set});
    b->Args({350, 256, set});
    b->Args({32, 256, set});
  }
}

BENCHMARK(BM_PackedLayer)->Apply(packed_shapes);

}  // namespace
}  // namespace flipnet::microbench

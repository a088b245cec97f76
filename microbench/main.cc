// The benchmarks' main: Google Benchmark's, except that it exits 1 when a benchmark failed its
// check or no benchmark matched the filter, so the CTest entry can tell (run_reporter.h).
#include <benchmark/benchmark.h>

#include <cstdio>

#include "microbench/run_reporter.h"

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  // The default display reporter is a static Google Benchmark owns: wrapped, never deleted.
  flipnet::microbench::RunReporter reporter(benchmark::CreateDefaultDisplayReporter());
  const size_t ran = benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  if (ran == 0) {
    std::fprintf(stderr, "flipnet_benchmarks: no benchmark matched the filter\n");
    return 1;
  }
  if (reporter.failed_runs() > 0) {
    std::fprintf(stderr, "flipnet_benchmarks: %d benchmark(s) failed their check\n",
                 reporter.failed_runs());
    return 1;
  }
  return 0;
}

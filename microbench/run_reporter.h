// Google Benchmark's own display reporter (console, JSON or CSV as --benchmark_format says),
// wrapped to count runs whose check failed, and to fit the obs_len sweep's step times to
// a + b*obs_len and to a + b*obs_len*log2(obs_len) once the run is over (to stderr, so JSON on
// stdout stays valid).
#pragma once

#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace flipnet::microbench {

class RunReporter : public benchmark::BenchmarkReporter {
 public:
  explicit RunReporter(benchmark::BenchmarkReporter* inner) : inner_(inner) {}

  bool ReportContext(const Context& context) override { return inner_->ReportContext(context); }
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;

  int failed_runs() const { return failed_runs_; }

 private:
  void print_sweep(std::ostream& out) const;

  benchmark::BenchmarkReporter* inner_;
  int failed_runs_ = 0;
  // Sweep family -> obs_len -> step times in microseconds (one per repetition).
  std::map<std::string, std::map<int64_t, std::vector<double>>> sweep_;
};

}  // namespace flipnet::microbench

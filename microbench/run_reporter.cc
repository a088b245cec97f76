#include "microbench/run_reporter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace flipnet::microbench {
namespace {

const char* const kRuntimeSweep = "BM_PolicyStepObsLen";
const char* const kFullSweep = "BM_FullRecomputeStepObsLen";

double microseconds(const benchmark::BenchmarkReporter::Run& run) {
  const double t = run.GetAdjustedRealTime();
  switch (run.time_unit) {
    case benchmark::kNanosecond:
      return t * 1e-3;
    case benchmark::kMicrosecond:
      return t;
    case benchmark::kMillisecond:
      return t * 1e3;
    case benchmark::kSecond:
      return t * 1e6;
  }
  return t;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Line {
  double a = 0.0, b = 0.0, r2 = 0.0;
};

// Least squares y = a + b x.
Line fit(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0.0, my = 0.0;
  for (size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  Line line;
  line.b = sxx > 0.0 ? sxy / sxx : 0.0;
  line.a = my - line.b * mx;
  line.r2 = syy > 0.0 ? sxy * sxy / (sxx * syy) : 1.0;
  return line;
}

}  // namespace

void RunReporter::ReportRuns(const std::vector<Run>& runs) {
  for (const Run& run : runs) {
    if (run.error_occurred) ++failed_runs_;
    const std::string& family = run.run_name.function_name;
    const auto obs_len = run.counters.find("obs_len");
    if (run.error_occurred || obs_len == run.counters.end() ||
        (family != kRuntimeSweep && family != kFullSweep))
      continue;
    // With repetitions, their median replaces them (with aggregates only, it is all there is).
    const bool median_of_repetitions =
        run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
    if (run.run_type == Run::RT_Iteration || median_of_repetitions) {
      std::vector<double>& times = sweep_[family][std::llround(obs_len->second.value)];
      if (median_of_repetitions) times.clear();
      times.push_back(microseconds(run));
    }
  }
  inner_->ReportRuns(runs);
}

void RunReporter::Finalize() {
  inner_->Finalize();
  if (!sweep_.empty()) print_sweep(inner_->GetErrorStream());
}

void RunReporter::print_sweep(std::ostream& out) const {
  char line[160];
  out << "\nobs_len sweep (obs_dim 17, hidden 256,256, action 6): step time in us, medians\n";
  const auto runtime = sweep_.find(kRuntimeSweep), full = sweep_.find(kFullSweep);
  if (runtime != sweep_.end() && full != sweep_.end()) {
    std::snprintf(line, sizeof line, "%8s %12s %16s %8s\n", "obs_len", "runtime", "full recompute",
                  "ratio");
    out << line;
    for (const auto& [l, times] : runtime->second) {
      const auto other = full->second.find(l);
      if (other == full->second.end()) continue;
      const double t = median(times), f = median(other->second);
      std::snprintf(line, sizeof line, "%8lld %12.3f %16.3f %8.1f\n", static_cast<long long>(l), t,
                    f, f / t);
      out << line;
    }
  }
  for (const auto& [family, by_len] : sweep_) {
    std::vector<double> x, xlogx, y;
    for (const auto& [l, t] : by_len) {
      const double n = static_cast<double>(l);
      x.push_back(n);
      xlogx.push_back(n * std::log2(n));
      y.push_back(median(t));
    }
    if (x.size() < 3) continue;  // a line through two points proves nothing
    const Line linear = fit(x, y), nlogn = fit(xlogx, y);
    std::snprintf(line, sizeof line,
                  "%-27s %.3f + %.5f*L us (R^2 %.4f);  a + b*L*log2(L): R^2 %.4f\n", family.c_str(),
                  linear.a, linear.b, linear.r2, nlogn.r2);
    out << line;
  }
}

}  // namespace flipnet::microbench

#include "tools/sim/run_metrics.h"

#include <cmath>

#include "tools/common/tool_error.h"

namespace flipnet::tools::sim {

RunMetrics measure_run(const RunTrace& trace) {
  const size_t n = trace.steps();
  if (n < 2 || trace.actions.size() != n)
    throw ToolError("metrics need at least 2 steps with an action each, the run has " +
                    std::to_string(n));
  RunMetrics metrics;
  metrics.seed = trace.seed;
  double cost_sum = 0.0;
  for (double c : trace.stage_costs) cost_sum += c;
  metrics.cost = cost_sum / static_cast<double>(n);

  const size_t dims = trace.actions[0].size();
  metrics.action_fluctuation_per_dim.assign(dims, 0.0);
  for (size_t t = 1; t < n; ++t) {
    for (size_t j = 0; j < dims; ++j)
      metrics.action_fluctuation_per_dim[j] +=
          std::fabs(trace.actions[t][j] - trace.actions[t - 1][j]);
  }
  double dim_sum = 0.0;
  for (double& af : metrics.action_fluctuation_per_dim) {
    af /= static_cast<double>(n - 1);
    dim_sum += af;
  }
  metrics.action_fluctuation = dims == 0 ? 0.0 : dim_sum / static_cast<double>(dims);
  return metrics;
}

Spread spread_of(const std::vector<double>& values) {
  Spread s;
  if (values.empty()) return s;
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  if (values.size() < 2) return s;
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(squares / static_cast<double>(values.size() - 1));
  return s;
}

ControllerStatistics statistics_of(std::vector<RunMetrics> runs) {
  ControllerStatistics stats;
  stats.runs = std::move(runs);
  std::vector<double> costs, fluctuations;
  for (const RunMetrics& run : stats.runs) {
    costs.push_back(run.cost);
    fluctuations.push_back(run.action_fluctuation);
  }
  stats.cost = spread_of(costs);
  stats.action_fluctuation = spread_of(fluctuations);
  if (!stats.runs.empty()) {
    const size_t dims = stats.runs[0].action_fluctuation_per_dim.size();
    for (size_t j = 0; j < dims; ++j) {
      std::vector<double> per_dim;
      for (const RunMetrics& run : stats.runs) per_dim.push_back(run.action_fluctuation_per_dim[j]);
      stats.action_fluctuation_per_dim.push_back(spread_of(per_dim).mean);
    }
  }
  return stats;
}

Ratios ratios_of(const ControllerStatistics& model, const ControllerStatistics& baseline) {
  Ratios r;
  if (model.action_fluctuation.mean > 0.0)
    r.action_fluctuation = baseline.action_fluctuation.mean / model.action_fluctuation.mean;
  if (baseline.cost.mean > 0.0) r.cost = model.cost.mean / baseline.cost.mean;
  return r;
}

}  // namespace flipnet::tools::sim

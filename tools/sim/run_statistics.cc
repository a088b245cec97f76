#include "tools/sim/run_statistics.h"

#include <cmath>

namespace flipnet::tools::sim {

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

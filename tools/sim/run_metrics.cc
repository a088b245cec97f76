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

}  // namespace flipnet::tools::sim

// The two figures of one run (docs/simulation.md, "Metrics"), from its trace of N steps:
//   cost                = (1/N) sum_{t=0}^{N-1} c_t, the mean stage cost (never negative);
//   action_fluctuation  = per action dimension j, (1/(N-1)) sum_{t=1}^{N-1} |u_t,j - u_{t-1,j}|
//                         of the clamped action, and its mean over the dimensions.
#pragma once

#include <cstdint>
#include <vector>

#include "tools/sim/run_trace.h"

namespace flipnet::tools::sim {

struct RunMetrics {
  uint64_t seed = 0;
  double cost = 0.0;
  double action_fluctuation = 0.0;  // mean over dimensions
  std::vector<double> action_fluctuation_per_dim;
};

// Needs at least 2 steps (ToolError otherwise).
RunMetrics measure_run(const RunTrace& trace);

}  // namespace flipnet::tools::sim

// What one run measured: its trace, its figures, and the figures over the runs of a level.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace flipnet::tools::sim {

// Everything one closed-loop run saw, step by step (index t = 0 .. steps-1).
struct RunTrace {
  uint64_t seed = 0;
  std::vector<double> initial_state;
  std::vector<std::vector<double>> states;       // at step t, before the action
  std::vector<std::vector<float>> observations;  // what the controller saw at t (with noise)
  std::vector<std::vector<double>> actions;      // the clamped action applied at t
  std::vector<double> stage_costs;               // the cost of that action in that state

  size_t steps() const { return stage_costs.size(); }
};

// The two figures of one run (docs/simulation.md, "Metrics"), from its trace of N steps:
//   cost                = (1/N) sum_{t=0}^{N-1} c_t, the mean stage cost (never negative);
//   action_fluctuation  = per action dimension j, (1/(N-1)) sum_{t=1}^{N-1} |u_t,j - u_{t-1,j}|
//                         of the clamped action, and its mean over the dimensions.
struct RunMetrics {
  uint64_t seed = 0;
  double cost = 0.0;
  double action_fluctuation = 0.0;  // mean over dimensions
  std::vector<double> action_fluctuation_per_dim;
};

// Needs at least 2 steps (ToolError otherwise).
RunMetrics measure_run(const RunTrace& trace);

// Figures over the R runs of one controller at one noise level, and the comparison of a model
// with its baseline. The standard deviation is the sample one (divisor R - 1; 0 for one run).
// Ratios are of the means: action fluctuation baseline / model (above 1: the model is smoother)
// and cost model / baseline (below 1: the model controls better); absent when the denominator
// is 0.
struct Spread {
  double mean = 0.0;
  double sd = 0.0;
};

Spread spread_of(const std::vector<double>& values);

struct ControllerStatistics {
  std::vector<RunMetrics> runs;
  Spread cost;
  Spread action_fluctuation;                       // of the per-run mean over dimensions
  std::vector<double> action_fluctuation_per_dim;  // mean over runs, per dimension
};

ControllerStatistics statistics_of(std::vector<RunMetrics> runs);

struct Ratios {
  std::optional<double> action_fluctuation;  // baseline / model
  std::optional<double> cost;                // model / baseline
};

Ratios ratios_of(const ControllerStatistics& model, const ControllerStatistics& baseline);

}  // namespace flipnet::tools::sim

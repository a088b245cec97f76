// Figures over the R runs of one controller at one noise level, and the comparison of a model
// with its baseline. The standard deviation is the sample one (divisor R - 1; 0 for one run).
// Ratios are of the means: action fluctuation baseline / model (above 1: the model is smoother)
// and cost model / baseline (below 1: the model controls better); absent when the denominator
// is 0.
#pragma once

#include <optional>
#include <vector>

#include "tools/sim/run_metrics.h"

namespace flipnet::tools::sim {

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

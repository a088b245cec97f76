// The whole comparison flipnet-sim makes: for each noise level, R runs (seeds S .. S+R-1) of the
// model and, with the same seeds (so the same initial states and noise sequences), of the
// baseline. The traces of run 1 at the first level are kept for the CSV and SVG.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "tools/sim/closed_loop.h"
#include "tools/sim/run_statistics.h"

namespace flipnet::tools::sim {

struct ExperimentSetup {
  size_t steps = 200;
  uint64_t first_seed = 1;
  uint64_t runs = 1;
  std::vector<NoiseSpec> levels;  // at least one
  std::optional<std::vector<double>> initial_state;
};

struct LevelResult {
  NoiseSpec noise;
  ControllerStatistics model;
  std::optional<ControllerStatistics> baseline;
  std::optional<Ratios> ratios;  // with a baseline
};

struct ExperimentResult {
  std::vector<LevelResult> levels;
  RunTrace model_trace;  // run 1, first level
  std::optional<RunTrace> baseline_trace;
};

// `baseline` may be null. Throws ToolError from the first failing run.
ExperimentResult run_experiment(Plant& plant, Controller& model, Controller* baseline,
                                const ExperimentSetup& setup);

}  // namespace flipnet::tools::sim

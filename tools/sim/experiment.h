// One closed-loop run, and the experiment of many: what flipnet-sim and flipnet-plant run.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "tools/sim/controller.h"
#include "tools/sim/observation_noise.h"
#include "tools/sim/plant.h"
#include "tools/sim/run_metrics.h"

namespace flipnet::tools::sim {

// One closed-loop run of plant and controller in one process. The run's generator (SimRandom,
// seeded with the run's seed) first draws the initial state, one uniform per component in
// order (drawn even when the state is given, so the noise of a seed never depends on that),
// then the noise, per step per component in order. Each step t:
//   obs = float(observation + noise);  u = controller(obs);  cost += stage_cost(u);  advance(u).
struct RunSetup {
  uint64_t seed = 1;
  NoiseSpec noise;
  size_t steps = 200;
  std::optional<std::vector<double>> initial_state;  // replaces the drawn one
};

// The initial state the generator draws for `seed`: uniform in the plant's ranges.
std::vector<double> draw_initial_state(const Plant& plant, SimRandom& random);

// Resets plant and controller, then runs. Throws ToolError naming the step on failure.
RunTrace run_closed_loop(Plant& plant, Controller& controller, const RunSetup& setup);

// The whole comparison flipnet-sim makes: for each noise level, R runs (seeds S .. S+R-1) of the
// model and, with the same seeds (so the same initial states and noise sequences), of the
// baseline. The traces of run 1 at the first level are kept for the CSV and SVG.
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

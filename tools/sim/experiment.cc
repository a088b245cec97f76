#include "tools/sim/experiment.h"

#include <utility>

namespace flipnet::tools::sim {
namespace {

// R runs of one controller at one level; the first trace goes to `first_trace` if given.
ControllerStatistics run_level(Plant& plant, Controller& controller, const ExperimentSetup& setup,
                               const NoiseSpec& noise, RunTrace* first_trace) {
  std::vector<RunMetrics> runs;
  for (uint64_t r = 0; r < setup.runs; ++r) {
    RunSetup run{setup.first_seed + r, noise, setup.steps, setup.initial_state};
    RunTrace trace = run_closed_loop(plant, controller, run);
    runs.push_back(measure_run(trace));
    if (r == 0 && first_trace != nullptr) *first_trace = std::move(trace);
  }
  return statistics_of(std::move(runs));
}

}  // namespace

ExperimentResult run_experiment(Plant& plant, Controller& model, Controller* baseline,
                                const ExperimentSetup& setup) {
  ExperimentResult result;
  for (size_t i = 0; i < setup.levels.size(); ++i) {
    const bool first = i == 0;
    LevelResult level;
    level.noise = setup.levels[i];
    level.model =
        run_level(plant, model, setup, level.noise, first ? &result.model_trace : nullptr);
    if (baseline != nullptr) {
      if (first) result.baseline_trace.emplace();
      level.baseline = run_level(plant, *baseline, setup, level.noise,
                                 first ? &*result.baseline_trace : nullptr);
      level.ratios = ratios_of(level.model, *level.baseline);
    }
    result.levels.push_back(std::move(level));
  }
  return result;
}

}  // namespace flipnet::tools::sim

#include "tools/sim/experiment.h"

#include <utility>

namespace flipnet::tools::sim {

std::vector<double> draw_initial_state(const Plant& plant, SimRandom& random) {
  const PlantInfo& info = plant.info();
  std::vector<double> state(plant.state_dim());
  for (size_t i = 0; i < state.size(); ++i)
    state[i] = random.uniform(info.initial_low[i], info.initial_high[i]);
  return state;
}

RunTrace run_closed_loop(Plant& plant, Controller& controller, const RunSetup& setup) {
  SimRandom random(setup.seed);
  const std::vector<double> drawn = draw_initial_state(plant, random);
  RunTrace trace;
  trace.seed = setup.seed;
  trace.initial_state = setup.initial_state ? *setup.initial_state : drawn;
  plant.reset(trace.initial_state);
  controller.reset();
  for (size_t t = 0; t < setup.steps; ++t) {
    std::vector<double> observation = plant.observation();
    add_noise(setup.noise, random, observation);
    const std::vector<float> seen(observation.begin(), observation.end());
    const std::vector<float> output = controller.act(seen);
    const std::vector<double> action(output.begin(), output.end());
    trace.states.push_back(plant.state());
    trace.observations.push_back(seen);
    trace.actions.push_back(plant.applied_action(action));
    trace.stage_costs.push_back(plant.stage_cost(action));
    plant.advance(action);
  }
  return trace;
}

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

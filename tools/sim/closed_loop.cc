#include "tools/sim/closed_loop.h"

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

}  // namespace flipnet::tools::sim

// One closed-loop run of plant and controller in one process. The run's generator (SimRandom,
// seeded with the run's seed) first draws the initial state, one uniform per component in
// order (drawn even when the state is given, so the noise of a seed never depends on that),
// then the noise, per step per component in order. Each step t:
//   obs = float(observation + noise);  u = controller(obs);  cost += stage_cost(u);  advance(u).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "tools/sim/controller.h"
#include "tools/sim/observation_noise.h"
#include "tools/sim/plant.h"
#include "tools/sim/run_trace.h"

namespace flipnet::tools::sim {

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

}  // namespace flipnet::tools::sim

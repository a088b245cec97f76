// Everything one closed-loop run saw, step by step (index t = 0 .. steps-1).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace flipnet::tools::sim {

struct RunTrace {
  uint64_t seed = 0;
  std::vector<double> initial_state;
  std::vector<std::vector<double>> states;       // at step t, before the action
  std::vector<std::vector<float>> observations;  // what the controller saw at t (with noise)
  std::vector<std::vector<double>> actions;      // the clamped action applied at t
  std::vector<double> stage_costs;               // the cost of that action in that state

  size_t steps() const { return stage_costs.size(); }
};

}  // namespace flipnet::tools::sim

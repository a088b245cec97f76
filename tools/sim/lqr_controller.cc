#include "tools/sim/lqr_controller.h"

#include <algorithm>

#include "tools/sim/lqr_gain.h"

namespace flipnet::tools::sim {

LqrController::LqrController(const Plant& plant)
    : plant_(plant), gain_(lqr_gain(plant.linearization())) {}

std::vector<double> LqrController::action_for_state(const std::vector<double>& state) const {
  const Eigen::VectorXd u = -gain_ * Eigen::Map<const Eigen::VectorXd>(
                                         state.data(), static_cast<Eigen::Index>(state.size()));
  std::vector<double> action(static_cast<size_t>(u.size()));
  for (size_t i = 0; i < action.size(); ++i)
    action[i] = std::clamp(u[static_cast<Eigen::Index>(i)], -1.0, 1.0);
  return action;
}

std::vector<float> LqrController::act(const std::vector<float>& observation) {
  const std::vector<double> state =
      plant_.state_from_observation(std::vector<double>(observation.begin(), observation.end()));
  const std::vector<double> action = action_for_state(state);
  return std::vector<float>(action.begin(), action.end());
}

}  // namespace flipnet::tools::sim

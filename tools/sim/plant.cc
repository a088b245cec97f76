#include "tools/sim/plant.h"

#include <algorithm>
#include <cmath>

#include "tools/common/tool_error.h"

namespace flipnet::tools::sim {

void Plant::reset(const std::vector<double>& initial_state) {
  if (initial_state.size() != state_dim())
    throw ToolError(info().name + ": initial state has " + std::to_string(initial_state.size()) +
                    " values, the plant has " + std::to_string(state_dim()));
  for (size_t i = 0; i < initial_state.size(); ++i) {
    if (!std::isfinite(initial_state[i]))
      throw ToolError(info().name + ": initial state component " + std::to_string(i + 1) + " (" +
                      info().states[i].name + ") is NaN or infinite");
  }
  state_ = initial_state;
  step_ = 0;
}

std::vector<double> Plant::applied_action(const std::vector<double>& action) const {
  if (action.size() != action_dim())
    throw ToolError(info().name + ": step " + std::to_string(step_) + ": action has " +
                    std::to_string(action.size()) + " values, the plant takes " +
                    std::to_string(action_dim()));
  std::vector<double> clamped(action.size());
  for (size_t i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action[i]))
      throw ToolError(info().name + ": step " + std::to_string(step_) + ": action component " +
                      std::to_string(i + 1) + " is NaN or infinite");
    clamped[i] = std::clamp(action[i], -1.0, 1.0);
  }
  return clamped;
}

double Plant::stage_cost(const std::vector<double>& action) const {
  return cost(state_, applied_action(action));
}

void Plant::advance(const std::vector<double>& action) {
  state_ = next_state(state_, applied_action(action));
  ++step_;
}

}  // namespace flipnet::tools::sim

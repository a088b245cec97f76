#include "tools/sim/controller.h"

#include <algorithm>

#include "tools/common/tool_error.h"
#include "tools/sim/policy_controller.h"

namespace flipnet::tools::sim {

namespace {

constexpr int kMaxIterations = 100000;
constexpr double kRelativeTolerance = 1e-14;

Eigen::MatrixXd gain_for(const LinearQuadratic& p, const Eigen::MatrixXd& cost_to_go) {
  const Eigen::MatrixXd btp = p.b.transpose() * cost_to_go;
  return (p.r + btp * p.b).ldlt().solve(btp * p.a);
}

}  // namespace

Eigen::MatrixXd lqr_gain(const LinearQuadratic& problem) {
  Eigen::MatrixXd cost_to_go = problem.q;
  for (int i = 0; i < kMaxIterations; ++i) {
    const Eigen::MatrixXd k = gain_for(problem, cost_to_go);
    const Eigen::MatrixXd next =
        problem.q + problem.a.transpose() * cost_to_go * (problem.a - problem.b * k);
    const double change = (next - cost_to_go).cwiseAbs().maxCoeff();
    const double scale = std::max(1.0, next.cwiseAbs().maxCoeff());
    if (!next.allFinite()) break;
    cost_to_go = next;
    if (change <= kRelativeTolerance * scale) return gain_for(problem, cost_to_go);
  }
  throw ToolError("LQR: the Riccati iteration did not converge");
}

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

std::unique_ptr<Controller> make_controller(const ControllerChoice& choice, const Plant& plant) {
  if (choice.kind == ControllerChoice::Kind::kLqr) return std::make_unique<LqrController>(plant);
  return std::make_unique<PolicyController>(choice.path, plant);
}

}  // namespace flipnet::tools::sim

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

const PlantInfo& DoubleIntegrator::info() const {
  static const PlantInfo kInfo{
      "double-integrator",
      kDt,
      200,
      {{"position_m", "position [m]"}, {"velocity_m_per_s", "velocity [m/s]"}},
      {{"obs_position_m", "position [m]"}, {"obs_velocity_m_per_s", "velocity [m/s]"}},
      {{"action_acceleration", "acceleration u [m/s^2]"}},
      {-2.0, -1.0},
      {2.0, 1.0}};
  return kInfo;
}

std::vector<double> DoubleIntegrator::observe(const std::vector<double>& state) const {
  return state;
}

std::vector<double> DoubleIntegrator::state_from_observation(const std::vector<double>& obs) const {
  return obs;
}

double DoubleIntegrator::cost(const std::vector<double>& state,
                              const std::vector<double>& action) const {
  const double p = state[0], v = state[1], a = action[0];
  return p * p + 0.1 * v * v + 0.01 * a * a;
}

std::vector<double> DoubleIntegrator::next_state(const std::vector<double>& state,
                                                 const std::vector<double>& action) const {
  const double p = state[0], v = state[1], a = action[0];
  return {p + kDt * v, v + kDt * a};
}

LinearQuadratic DoubleIntegrator::linearization() const {
  LinearQuadratic lq;
  lq.a = Eigen::Matrix2d{{1.0, kDt}, {0.0, 1.0}};
  lq.b = Eigen::Vector2d{0.0, kDt};
  lq.q = Eigen::Vector2d{1.0, 0.1}.asDiagonal();
  lq.r = Eigen::MatrixXd::Constant(1, 1, 0.01);
  return lq;
}

const PlantInfo& LaneKeeping::info() const {
  static const PlantInfo kInfo{
      "lane-keeping",
      kDt,
      200,
      {{"lateral_offset_m", "lateral offset [m]"}, {"heading_error_rad", "heading error [rad]"}},
      {{"obs_lateral_offset_m", "lateral offset [m]"},
       {"obs_heading_error_deg", "heading error [deg]"}},
      {{"action_steering", "steering u [0.1 rad]"}},
      {-1.0, -0.05},
      {1.0, 0.05}};
  return kInfo;
}

std::vector<double> LaneKeeping::observe(const std::vector<double>& state) const {
  return {state[0], state[1] * kDegreesPerRadian};
}

std::vector<double> LaneKeeping::state_from_observation(const std::vector<double>& obs) const {
  return {obs[0], obs[1] / kDegreesPerRadian};
}

double LaneKeeping::cost(const std::vector<double>& state,
                         const std::vector<double>& action) const {
  const double e_y = state[0], e_psi = state[1], u = action[0];
  return e_y * e_y + 1.0 * e_psi * e_psi + 0.01 * u * u;
}

// Written in the twin's evaluation order, so both round alike.
std::vector<double> LaneKeeping::next_state(const std::vector<double>& state,
                                            const std::vector<double>& action) const {
  const double e_y = state[0], e_psi = state[1];
  const double delta = kMaxSteer * action[0];
  return {e_y + kDt * kSpeed * std::sin(e_psi),
          e_psi + kDt * (kSpeed / kWheelbase) * std::tan(delta)};
}

// sin(e_psi) ~ e_psi and tan(delta) ~ delta = kMaxSteer u near the origin.
LinearQuadratic LaneKeeping::linearization() const {
  LinearQuadratic lq;
  lq.a = Eigen::Matrix2d{{1.0, kDt * kSpeed}, {0.0, 1.0}};
  lq.b = Eigen::Vector2d{0.0, kDt * (kSpeed / kWheelbase) * kMaxSteer};
  lq.q = Eigen::Vector2d{1.0, 1.0}.asDiagonal();
  lq.r = Eigen::MatrixXd::Constant(1, 1, 0.01);
  return lq;
}

std::vector<std::string> plant_names() {
  return {"double-integrator", "lane-keeping"};
}

std::unique_ptr<Plant> make_plant(const std::string& name) {
  if (name == "double-integrator") return std::make_unique<DoubleIntegrator>();
  if (name == "lane-keeping") return std::make_unique<LaneKeeping>();
  std::string known;
  for (const std::string& n : plant_names()) known += (known.empty() ? "" : ", ") + n;
  throw ToolError("--plant: unknown plant '" + name + "' (known: " + known + ")");
}

}  // namespace flipnet::tools::sim

#include "tools/sim/lane_keeping.h"

#include <cmath>

namespace flipnet::tools::sim {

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

}  // namespace flipnet::tools::sim

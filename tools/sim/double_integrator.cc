#include "tools/sim/double_integrator.h"

namespace flipnet::tools::sim {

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

}  // namespace flipnet::tools::sim

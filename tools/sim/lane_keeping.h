// Lane keeping: the kinematic bicycle's lateral motion on a straight lane at a fixed speed
// V = 10 m/s, wheelbase Lw = 2.7 m, dt = 0.05 s. State (e_y [m] lateral offset, e_psi [rad]
// heading error), steering angle delta = 0.1 rad * clamp(u):
//   e_y' = e_y + dt V sin(e_psi),   e_psi' = e_psi + dt (V / Lw) tan(delta),
//   stage cost e_y^2 + 1.0 e_psi^2 + 0.01 u^2 (u clamped, e_psi in rad).
// Observed as (e_y [m], e_psi [deg]): a lane camera reports degrees, and a noise amplitude then
// means something per component. Initial e_y in [-1, 1] m, e_psi in [-0.05, 0.05] rad. The torch
// twin is tools/train/plants.py LaneKeeping.
#pragma once

#include "tools/sim/plant.h"

namespace flipnet::tools::sim {

class LaneKeeping : public Plant {
 public:
  static constexpr double kDt = 0.05;
  static constexpr double kSpeed = 10.0;     // m/s
  static constexpr double kWheelbase = 2.7;  // m
  static constexpr double kMaxSteer = 0.1;   // rad at u = 1
  static constexpr double kPi = 3.14159265358979323846;
  static constexpr double kDegreesPerRadian = 180.0 / kPi;

  const PlantInfo& info() const override;
  std::vector<double> state_from_observation(const std::vector<double>& obs) const override;
  LinearQuadratic linearization() const override;

 protected:
  std::vector<double> observe(const std::vector<double>& state) const override;
  double cost(const std::vector<double>& state, const std::vector<double>& action) const override;
  std::vector<double> next_state(const std::vector<double>& state,
                                 const std::vector<double>& action) const override;
};

}  // namespace flipnet::tools::sim

// The double integrator: a point mass pushed along a line. State (p [m], v [m/s]), action
// a = clamp(u) [m/s^2], explicit Euler with dt = 0.1 s:
//   p' = p + dt v,   v' = v + dt a,   stage cost p^2 + 0.1 v^2 + 0.01 a^2.
// Observed as (p, v). Initial p in [-2, 2] m, v in [-1, 1] m/s. The torch twin is
// tools/train/plants.py DoubleIntegrator.
#pragma once

#include "tools/sim/plant.h"

namespace flipnet::tools::sim {

class DoubleIntegrator : public Plant {
 public:
  static constexpr double kDt = 0.1;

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

// The LQR baseline: u = clamp(-K x) with K from the plant's linearization at the origin and its
// stage cost's Q and R (lqr_gain.h). The state x is recovered from the observation (undoing unit
// scaling such as lane-keeping's degrees), so the controller sees the same noise as a network.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "tools/sim/controller.h"
#include "tools/sim/plant.h"

namespace flipnet::tools::sim {

class LqrController : public Controller {
 public:
  explicit LqrController(const Plant& plant);

  void reset() override {}
  std::vector<float> act(const std::vector<float>& observation) override;

  // The control law in double: clamp(-K x) per component.
  std::vector<double> action_for_state(const std::vector<double>& state) const;
  const Eigen::MatrixXd& gain() const { return gain_; }

 private:
  const Plant& plant_;
  Eigen::MatrixXd gain_;
};

}  // namespace flipnet::tools::sim

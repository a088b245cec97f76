// A plant's linearization at the origin together with the quadratic weights of its stage cost:
// x' = A x + B u, cost x'Qx + u'Ru. This is all the LQR baseline needs to know about a plant.
#pragma once

#include <Eigen/Dense>

namespace flipnet::tools::sim {

struct LinearQuadratic {
  Eigen::MatrixXd a;  // state_dim x state_dim
  Eigen::MatrixXd b;  // state_dim x action_dim, per unit of network action u
  Eigen::MatrixXd q;  // state_dim x state_dim
  Eigen::MatrixXd r;  // action_dim x action_dim
};

}  // namespace flipnet::tools::sim

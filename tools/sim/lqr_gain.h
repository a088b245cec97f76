// The discrete-time infinite-horizon LQR gain, by Riccati iteration:
//   P <- Q + A'P A - A'P B (R + B'P B)^-1 B'P A,  starting from P = Q, until P stops changing;
//   K = (R + B'P B)^-1 B'P A, so that u = -K x minimises sum x'Qx + u'Ru.
#pragma once

#include <Eigen/Dense>

#include "tools/sim/linear_quadratic.h"

namespace flipnet::tools::sim {

// action_dim x state_dim. Throws ToolError if the iteration does not converge (an unstabilisable
// pair (A, B)).
Eigen::MatrixXd lqr_gain(const LinearQuadratic& problem);

}  // namespace flipnet::tools::sim

#include "tools/sim/lqr_gain.h"

#include "tools/common/tool_error.h"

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

}  // namespace flipnet::tools::sim

// What closes the loop in flipnet-sim: the runtime running a blob, or the LQR baseline. It sees
// the noisy observation as float32, as an ECU would, and returns the action as float32.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "tools/sim/plant.h"

namespace flipnet::tools::sim {

class Controller {
 public:
  virtual ~Controller() = default;

  // Forget all history; called at the start of every run.
  virtual void reset() = 0;
  // One control step. Throws ToolError naming the step on failure.
  virtual std::vector<float> act(const std::vector<float>& observation) = 0;
};

// Which controller a side of the comparison uses: a blob (--model, --baseline) or the LQR
// baseline (--controller lqr, --baseline-controller lqr).
struct ControllerChoice {
  enum class Kind { kBlob, kLqr };
  Kind kind = Kind::kBlob;
  std::string path;  // the blob, for kBlob

  // The blob's path, or "lqr": how reports name the controller.
  std::string label() const { return kind == Kind::kLqr ? "lqr" : path; }
};

// Loads the blob (checked against the plant) or builds the LQR gain. Throws ToolError.
std::unique_ptr<Controller> make_controller(const ControllerChoice& choice, const Plant& plant);

// The discrete-time infinite-horizon LQR gain, by Riccati iteration:
//   P <- Q + A'P A - A'P B (R + B'P B)^-1 B'P A,  starting from P = Q, until P stops changing;
//   K = (R + B'P B)^-1 B'P A, so that u = -K x minimises sum x'Qx + u'Ru.
// action_dim x state_dim. Throws ToolError if the iteration does not converge (an unstabilisable
// pair (A, B)).
Eigen::MatrixXd lqr_gain(const LinearQuadratic& problem);

// The LQR baseline: u = clamp(-K x) with K from the plant's linearization at the origin and its
// stage cost's Q and R (lqr_gain above). The state x is recovered from the observation (undoing
// unit scaling such as lane-keeping's degrees), so the controller sees the same noise as a network.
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

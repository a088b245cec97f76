// What closes the loop in flipnet-sim: the runtime running a blob, or the LQR baseline. It sees
// the noisy observation as float32, as an ECU would, and returns the action as float32.
#pragma once

#include <string>
#include <vector>

namespace flipnet::tools::sim {

class Controller {
 public:
  virtual ~Controller() = default;

  // Forget all history; called at the start of every run.
  virtual void reset() = 0;
  // One control step. Throws ToolError naming the step on failure.
  virtual std::vector<float> act(const std::vector<float>& observation) = 0;
};

}  // namespace flipnet::tools::sim

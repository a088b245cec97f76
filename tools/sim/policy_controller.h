// A FlipNet blob run by the runtime exactly as on the ECU (ports/linux LoadedPolicy: read,
// validate, prepare, init, self-test), as a Controller for the simulator.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "ports/linux/loaded_policy.h"
#include "tools/sim/controller.h"
#include "tools/sim/plant.h"

namespace flipnet::tools::sim {

class PolicyController : public Controller {
 public:
  // Loads `path` and checks its obs_dim and action_dim against `plant`. Throws ToolError.
  PolicyController(const std::string& path, const Plant& plant);

  void reset() override;
  std::vector<float> act(const std::vector<float>& observation) override;

 private:
  std::string path_;
  linux_port::LoadedPolicy loaded_;
  std::vector<float> action_;
  size_t step_ = 0;
};

}  // namespace flipnet::tools::sim

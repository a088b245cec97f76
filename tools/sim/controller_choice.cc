#include "tools/sim/controller_choice.h"

#include "tools/sim/lqr_controller.h"
#include "tools/sim/policy_controller.h"

namespace flipnet::tools::sim {

std::unique_ptr<Controller> make_controller(const ControllerChoice& choice, const Plant& plant) {
  if (choice.kind == ControllerChoice::Kind::kLqr) return std::make_unique<LqrController>(plant);
  return std::make_unique<PolicyController>(choice.path, plant);
}

}  // namespace flipnet::tools::sim

// Which controller a side of the comparison uses: a blob (--model, --baseline) or the LQR
// baseline (--controller lqr, --baseline-controller lqr).
#pragma once

#include <memory>
#include <string>

#include "tools/sim/controller.h"
#include "tools/sim/plant.h"

namespace flipnet::tools::sim {

struct ControllerChoice {
  enum class Kind { kBlob, kLqr };
  Kind kind = Kind::kBlob;
  std::string path;  // the blob, for kBlob

  // The blob's path, or "lqr": how reports name the controller.
  std::string label() const { return kind == Kind::kLqr ? "lqr" : path; }
};

// Loads the blob (checked against the plant) or builds the LQR gain. Throws ToolError.
std::unique_ptr<Controller> make_controller(const ControllerChoice& choice, const Plant& plant);

}  // namespace flipnet::tools::sim

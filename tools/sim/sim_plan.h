// The command line of flipnet-sim as given (text) and, checked, as the plan of what to run and
// write. Every check happens here, before anything runs, with a message naming the flag.
#pragma once

#include <optional>
#include <string>

#include "tools/sim/controller.h"
#include "tools/sim/experiment.h"

namespace flipnet::tools::sim {

struct SimArguments {
  std::string model, controller, baseline, baseline_controller;
  std::string plant;
  std::string noise;  // empty: not given
  std::string sweep, steps, seed = "1", runs = "1", initial_state;
  std::string csv, svg, json;
  bool force = false;
  bool quiet = false;
};

struct SimPlan {
  std::string plant;
  ControllerChoice model;
  std::optional<ControllerChoice> baseline;
  ExperimentSetup setup;
  bool sweep = false;
  std::string csv, svg, json;  // empty: not written
  bool force = false;
  bool quiet = false;
};

// Throws ToolError naming the flag and the value.
SimPlan plan_simulation(const SimArguments& arguments);

}  // namespace flipnet::tools::sim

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

// The run flags flipnet-sim and flipnet-plant share, as given: --steps (empty: the plant's
// default), --runs, --seed (of run 1) and --initial-state (empty: drawn from each run's seed).
struct RunFlags {
  const std::string& steps;
  const std::string& runs;
  const std::string& seed;
  const std::string& initial_state;
};

// Sets `setup`'s steps, runs, first seed and initial state for `plant` (`plant_name` in errors).
// Throws ToolError naming the flag and the value.
void parse_run_flags(const RunFlags& flags, const Plant& plant, const std::string& plant_name,
                     ExperimentSetup& setup);

}  // namespace flipnet::tools::sim

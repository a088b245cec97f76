#include "tools/plant/plant_plan.h"

#include <filesystem>
#include <limits>

#include "tools/can_binding/can_binding_flags.h"
#include "tools/common/number_text.h"
#include "tools/common/tool_error.h"
#include "tools/sim/plant.h"

namespace flipnet::tools::plant {
namespace {

// The same limits as flipnet-sim: long enough for any study, and run 1's trace fits in memory.
constexpr uint64_t kMaxSteps = 1000000;
constexpr uint64_t kMaxRuns = 100000;
constexpr uint64_t kMaxReplyTimeoutMs = 600000;
constexpr uint64_t kMaxReadyTimeoutS = 3600;

const std::string& required(const std::string& value, const char* flag, const char* what) {
  if (value.empty()) throw ToolError(std::string(flag) + " is required (" + what + ")");
  return value;
}

void check_outputs(const PlantPlan& plan) {
  if (!plan.json.empty() && plan.json == plan.csv)
    throw ToolError("--csv and --json name the same file " + plan.json);
  for (const std::string* path : {&plan.json, &plan.csv}) {
    std::error_code error;
    if (!path->empty() && !plan.force && std::filesystem::exists(*path, error))
      throw ToolError("output " + *path + " already exists; pass --force to overwrite it");
  }
}

}  // namespace

PlantPlan plan_plant_run(const PlantArguments& a) {
  PlantPlan plan;
  required(a.plant, "--plant", "double-integrator or lane-keeping");
  const auto plant = sim::make_plant(a.plant);
  plan.plant = a.plant;
  plan.interface = required(a.can, "--can", "the CAN interface, e.g. vcan0");
  plan.dbc = required(a.dbc, "--dbc", "the DBC the ECU's blob was exported with");
  plan.binding.obs = parse_signal_list(required(a.obs, "--obs", "the sensor signals"), "--obs");
  plan.binding.act = parse_signal_list(required(a.act, "--act", "the actuator signals"), "--act");
  plan.binding.status = required(a.status, "--status", "the ECU's status message");
  plan.binding.e2e = a.e2e;
  for (const std::string& item : a.e2e) parse_e2e_flag(item);  // the syntax, before the DBC

  sim::ExperimentSetup& setup = plan.setup;
  setup.levels = {a.noise.empty() ? sim::NoiseSpec{} : sim::parse_noise_spec(a.noise)};
  setup.steps = a.steps.empty()
                    ? plant->info().default_steps
                    : static_cast<size_t>(parse_count(a.steps, "--steps", 2, kMaxSteps));
  setup.runs = parse_count(a.runs, "--runs", 1, kMaxRuns);
  setup.first_seed =
      parse_count(a.seed, "--seed", 0, std::numeric_limits<uint64_t>::max() - setup.runs + 1);
  if (!a.initial_state.empty()) {
    const std::vector<double> state = parse_number_list(a.initial_state, "--initial-state");
    if (state.size() != plant->state_dim())
      throw ToolError("--initial-state: " + std::to_string(state.size()) + " values given, plant " +
                      a.plant + " has " + std::to_string(plant->state_dim()) + " states");
    setup.initial_state = state;
  }
  plan.timing.reply_timeout_ns =
      static_cast<int64_t>(
          parse_count(a.reply_timeout_ms, "--reply-timeout-ms", 1, kMaxReplyTimeoutMs)) *
      1000000;
  plan.timing.ready_timeout_ns =
      static_cast<int64_t>(
          parse_count(a.ready_timeout_s, "--ready-timeout-s", 1, kMaxReadyTimeoutS)) *
      1000000000;

  plan.json = a.json;
  plan.csv = a.csv;
  plan.force = a.force;
  plan.quiet = a.quiet;
  check_outputs(plan);
  return plan;
}

}  // namespace flipnet::tools::plant

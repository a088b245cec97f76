#include "tools/plant/plant_plan.h"

#include "tools/can_binding/can_binding_flags.h"
#include "tools/common/file_io.h"
#include "tools/common/number_text.h"
#include "tools/common/tool_error.h"
#include "tools/sim/plant.h"
#include "tools/sim/sim_plan.h"

namespace flipnet::tools::plant {
namespace {

constexpr uint64_t kMaxReplyTimeoutMs = 600000;
constexpr uint64_t kMaxReadyTimeoutS = 3600;

const std::string& required(const std::string& value, const char* flag, const char* what) {
  if (value.empty()) throw ToolError(std::string(flag) + " is required (" + what + ")");
  return value;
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
  sim::parse_run_flags({a.steps, a.runs, a.seed, a.initial_state}, *plant, a.plant, setup);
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
  check_outputs_free({{"--csv", plan.csv}, {"--json", plan.json}}, plan.force);
  return plan;
}

}  // namespace flipnet::tools::plant

#include "tools/ecu/ecu_options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "runtime/can/can_frame.h"
#include "tools/common/number_text.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools::ecu {

uint32_t parse_can_id(const std::string& text, const char* flag, bool* extended) {
  errno = 0;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 0);
  if (text.empty() || text[0] == '-' || end != text.c_str() + text.size() || errno != 0)
    throw ToolError(std::string(flag) + " '" + text + "': not a CAN id (e.g. 0x700)");
  if (value > can::kMaxExtendedId)
    throw ToolError(std::string(flag) + " '" + text + "': above the 29-bit maximum 0x1FFFFFFF");
  *extended = value > can::kMaxStandardId;
  return static_cast<uint32_t>(value);
}

EcuPlan plan_ecu(const EcuArguments& a) {
  EcuPlan plan;
  plan.arguments = a;
  if (a.model.empty()) throw ToolError("--model is required (a .flip blob with a CAN binding)");
  if (a.can.empty()) throw ToolError("--can is required (a CAN interface, e.g. can0 or vcan0)");
  check_range(a.period_us, 100, 10000000, "--period-us", " us");
  plan.period_ns = a.period_us * 1000;
  const int64_t deadline_us = a.deadline_us == 0 ? a.period_us / 2 : a.deadline_us;
  check_range(deadline_us, 1, a.period_us, "--deadline-us", " us (at most the period)");
  plan.deadline_ns = deadline_us * 1000;
  if (a.stale_ms != 0) check_range(a.stale_ms, 1, 600000, "--stale-ms", " ms");
  plan.stale_ns = a.stale_ms * 1000000;
  check_range(a.recover_cycles, 1, 1000000, "--recover-cycles", "");
  check_range(a.miss_limit, 1, 1000000, "--miss-limit", "");
  check_range(a.e2e_fault_limit, 1, 1000000, "--e2e-fault-limit", "");
  check_range(a.max_drain, 1, 4096, "--max-drain", " frames");
  if (a.rt_priority != 0) check_range(a.rt_priority, 1, 99, "--rt-priority", " (SCHED_FIFO)");
  if (a.cpu != -1) check_range(a.cpu, 0, 1023, "--cpu", "");
  if (!(a.duration_s >= 0.0) || a.duration_s > 1e7)
    throw ToolError("--duration-s: must be 0 (until a signal) to 1e7 seconds");
  plan.duration_ns = static_cast<int64_t>(std::llround(a.duration_s * 1e9));
  if (a.safe_action == "zero") {
    plan.safe_kind = control::SafeActionKind::kZero;
  } else if (a.safe_action == "hold") {
    plan.safe_kind = control::SafeActionKind::kHold;
  } else {
    plan.safe_kind = control::SafeActionKind::kFixed;
    plan.safe_values = parse_number_list(a.safe_action, "--safe-action");
  }
  if (!a.status_id.empty()) {
    plan.has_status = true;
    plan.status_id = parse_can_id(a.status_id, "--status-id", &plan.status_extended);
  }
  return plan;
}

control::LoopConfig make_loop_config(const EcuPlan& plan, const can::IoBinding& binding,
                                     uint32_t action_dim) {
  control::LoopConfig config;
  const EcuArguments& a = plan.arguments;
  config.deadline_ns = plan.deadline_ns;
  config.stale_ns = plan.stale_ns;
  config.supervisor.recover_cycles = static_cast<uint32_t>(a.recover_cycles);
  config.supervisor.miss_limit = static_cast<uint32_t>(a.miss_limit);
  config.e2e_fault_limit = static_cast<uint32_t>(a.e2e_fault_limit);
  config.max_drain_frames = static_cast<uint32_t>(a.max_drain);
  config.send_status = plan.has_status;
  config.status_id = plan.status_id;
  config.status_extended = plan.status_extended;
  config.safe_action.kind = plan.safe_kind;
  if (plan.safe_kind == control::SafeActionKind::kFixed) {
    if (plan.safe_values.size() != action_dim)
      throw ToolError("--safe-action: " + std::to_string(plan.safe_values.size()) +
                      " values, the model has " + std::to_string(action_dim) + " actions");
    config.safe_action.count = action_dim;
    for (uint32_t i = 0; i < action_dim; ++i)
      config.safe_action.values[i] = static_cast<float>(plan.safe_values[i]);
  }
  // --stale-ms below a message's cycle time would call every cycle stale: refuse it.
  for (uint32_t m = 0; m < binding.message_count && plan.stale_ns > 0; ++m) {
    const uint32_t cycle_ms = binding.messages[m].cycle_time_ms;
    if (binding.is_receive(m) && cycle_ms > 0 && plan.stale_ns < int64_t{cycle_ms} * 1000000)
      throw ToolError("--stale-ms " + std::to_string(a.stale_ms) + ": below the cycle time of " +
                      binding.message_name(m) + " (" + std::to_string(cycle_ms) +
                      " ms): every cycle would find it stale");
  }
  if (!a.trigger.empty()) {
    uint32_t m = binding.find_message_by_name(a.trigger.c_str());
    if (m == can::kNoMessage && (a.trigger[0] >= '0' && a.trigger[0] <= '9')) {
      bool extended = false;
      const uint32_t id = parse_can_id(a.trigger, "--trigger", &extended);
      m = binding.find_message(id, extended);
    }
    if (m == can::kNoMessage || !binding.is_receive(m)) {
      std::string known;
      for (uint32_t i = 0; i < binding.message_count; ++i) {
        if (!binding.is_receive(i)) continue;
        std::ostringstream name;
        name << (known.empty() ? "" : ", ") << binding.message_name(i) << " (0x" << std::hex
             << binding.messages[i].id << ")";
        known += name.str();
      }
      throw ToolError("--trigger '" + a.trigger + "': not a received message of the blob's " +
                      "binding; received: " + known);
    }
    config.trigger_message = m;
    // The default deadline is half of what separates two cycles: in trigger mode that is the
    // trigger's own cycle time, not the (longer) timeout.
    const uint32_t cycle_ms = binding.messages[m].cycle_time_ms;
    if (a.deadline_us == 0 && cycle_ms > 0 && int64_t{cycle_ms} * 500000 < config.deadline_ns)
      config.deadline_ns = int64_t{cycle_ms} * 500000;
  }
  return config;
}

std::vector<std::string> timing_warnings(const EcuPlan& plan, const can::IoBinding& binding,
                                         const control::LoopConfig& config) {
  std::vector<std::string> warnings;
  if (config.trigger_message != can::kNoMessage) {
    const uint32_t cycle_ms = binding.messages[config.trigger_message].cycle_time_ms;
    if (cycle_ms > 0 && plan.period_ns < int64_t{cycle_ms} * 1500000)
      warnings.push_back("--period-us " + std::to_string(plan.arguments.period_us) +
                         " is the trigger timeout and is shorter than 1.5 x the cycle time of " +
                         binding.message_name(config.trigger_message) + " (" +
                         std::to_string(cycle_ms) +
                         " ms): ordinary jitter will give timeout cycles (safe action)");
  }
  return warnings;
}

}  // namespace flipnet::tools::ecu

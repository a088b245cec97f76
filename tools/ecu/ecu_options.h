// flipnet-ecu's command line, checked: every value is range-checked here with a message naming
// the flag, and what needs the model (the trigger message, the safe-action count, the status id
// against the binding) in make_loop_config once the blob is loaded. Throws ToolError.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/can/io_binding.h"
#include "runtime/control/loop_config.h"

namespace flipnet::tools::ecu {

// As the user typed them (CLI11 fills this).
struct EcuArguments {
  std::string model, can, trigger, safe_action = "zero", status_id, stats_json;
  int64_t period_us = 10000;
  int64_t deadline_us = 0;  // 0: half the period
  int64_t stale_ms = 0;     // 0: the blob's per-message timeouts
  int64_t recover_cycles = 10, miss_limit = 3, e2e_fault_limit = 3, max_drain = 64;
  int64_t rt_priority = 0, cpu = -1;
  double duration_s = 0.0;  // 0: until SIGINT/SIGTERM
  bool no_self_test = false, force = false, quiet = false;
};

struct EcuPlan {
  EcuArguments arguments;
  int64_t period_ns = 0;
  int64_t deadline_ns = 0;
  int64_t stale_ns = 0;
  int64_t duration_ns = 0;
  bool has_status = false;
  uint32_t status_id = 0;
  bool status_extended = false;
  control::SafeActionKind safe_kind = control::SafeActionKind::kZero;
  std::vector<double> safe_values;  // kFixed
};

EcuPlan plan_ecu(const EcuArguments& arguments);

// The loop's configuration for this model and binding: resolves --trigger (a receive message's
// DBC name, or its id as 0x123) and checks --safe-action's count.
control::LoopConfig make_loop_config(const EcuPlan& plan, const can::IoBinding& binding,
                                     uint32_t action_dim);

// What the blob's cycle times say about the timing flags, as warnings (a loop that starts is
// better than one that refuses on a guess): --period-us in trigger mode shorter than 1.5 x the
// trigger message's cycle time, which turns ordinary jitter into timeout cycles.
std::vector<std::string> timing_warnings(const EcuPlan& plan, const can::IoBinding& binding,
                                         const control::LoopConfig& config);

// "0x100" or "256": a CAN id; ids above 0x7FF are 29-bit. Throws ToolError naming `flag`.
uint32_t parse_can_id(const std::string& text, const char* flag, bool* extended);

}  // namespace flipnet::tools::ecu

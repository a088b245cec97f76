// The ECU's status frame (FLIPNET_Status, sent after the action frames of every cycle), decoded
// through the DBC's signals. The state values are fixed by flipnet-ecu: 0 INIT, 1 WARMUP, 2 RUN,
// 3 DEGRADED, 4 STOPPED (shutdown); only RUN carries the policy's action, the others the safe
// action.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "runtime/can/can_frame.h"
#include "tools/plant/bus_binding.h"

namespace flipnet::tools::plant {

enum class EcuState : uint8_t { kInit = 0, kWarmup = 1, kRun = 2, kDegraded = 3, kStopped = 4 };

struct EcuStatus {
  uint32_t state = 0;  // as sent; EcuState when <= 4
  // The counters the DBC has signals for (the rest stay empty).
  std::optional<uint32_t> bus_state, alive, deadline_misses, stale_cycles, e2e_rejections, drops;

  bool running() const { return state == static_cast<uint32_t>(EcuState::kRun); }
};

// "INIT", "WARMUP", "RUN", "DEGRADED", or "state N".
std::string ecu_state_name(uint32_t state);
// "error-active", "error-warning", "error-passive", "bus-off", or "bus state N".
std::string ecu_bus_state_name(uint32_t bus_state);

// Throws ToolError for a frame of the status id with another length or frame kind.
EcuStatus decode_ecu_status(const StatusLayout& layout, const can::CanFrame& frame);

}  // namespace flipnet::tools::plant

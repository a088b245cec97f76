#include "tools/plant/ecu_status.h"

#include <cmath>
#include <string>

#include "runtime/can/signal_codec.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools::plant {
namespace {

// The status signals are unsigned integers of factor 1; a fraction would be a DBC mistake, so it
// is rounded rather than refused.
uint32_t decoded(const can::SignalLayout& layout, const can::CanFrame& frame, const char* name) {
  double value = 0.0;
  if (!can::decode_signal(layout, frame, &value).ok() || !(value >= 0.0) || value > 4294967295.0)
    throw ToolError(std::string("status signal ") + name + ": cannot decode a whole number");
  return static_cast<uint32_t>(std::lround(value));
}

std::optional<uint32_t> decoded(const std::optional<can::SignalLayout>& layout,
                                const can::CanFrame& frame, const char* name) {
  if (!layout) return std::nullopt;
  return decoded(*layout, frame, name);
}

}  // namespace

std::string ecu_state_name(uint32_t state) {
  static const char* const kNames[] = {"INIT", "WARMUP", "RUN", "DEGRADED", "STOPPED"};
  return state < 5 ? kNames[state] : "state " + std::to_string(state);
}

std::string ecu_bus_state_name(uint32_t bus_state) {
  static const char* const kNames[] = {"error-active", "error-warning", "error-passive", "bus-off"};
  return bus_state < 4 ? kNames[bus_state] : "bus state " + std::to_string(bus_state);
}

EcuStatus decode_ecu_status(const StatusLayout& layout, const can::CanFrame& frame) {
  const BusMessage& m = layout.message;
  if ((frame.fd != 0) != m.fd || frame.length != m.length)
    throw ToolError(m.name + ": a frame of " + std::to_string(frame.length) + " bytes" +
                    (frame.fd ? " (CAN FD)" : "") + " arrived; the DBC says " +
                    std::to_string(m.length) + (m.fd ? " (CAN FD)" : ""));
  EcuStatus s;
  s.state = decoded(layout.state, frame, "FLIPNET_State");
  s.bus_state = decoded(layout.bus_state, frame, "FLIPNET_BusState");
  s.alive = decoded(layout.alive, frame, "FLIPNET_Alive");
  s.deadline_misses = decoded(layout.deadline_misses, frame, "FLIPNET_DeadlineMisses");
  s.stale_cycles = decoded(layout.stale_cycles, frame, "FLIPNET_StaleCycles");
  s.e2e_rejections = decoded(layout.e2e_rejections, frame, "FLIPNET_E2eRejections");
  s.drops = decoded(layout.drops, frame, "FLIPNET_Drops");
  return s;
}

}  // namespace flipnet::tools::plant

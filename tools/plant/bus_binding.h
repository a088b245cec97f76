// What flipnet-plant sends and receives, resolved from the DBC and the flags once at start: the
// sensor messages (the --obs signals, sent), the actuator messages (the --act signals, received)
// and the ECU's status message (--status), each with its runtime signal layouts and, where --e2e
// names it, the E2E Profile 05 settings the exporter would compile into the ECU's blob.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "runtime/can/can_frame.h"
#include "runtime/can/e2e_profile05.h"
#include "runtime/can/signal_layout.h"
#include "tools/can_peer/sensor_frames.h"
#include "tools/dbc/dbc_model.h"
#include "tools/sim/plant.h"

namespace flipnet::tools::plant {

// The status frame: FLIPNET_State is required, the counters are read when the DBC has them.
struct StatusLayout {
  BusMessage message;  // signals unused
  can::SignalLayout state{};
  std::optional<can::SignalLayout> bus_state, alive, deadline_misses, stale_cycles, e2e_rejections,
      drops;
};

struct BusBinding {
  std::vector<BusMessage> sensors;    // in order of first use by --obs
  std::vector<BusMessage> actuators;  // in order of first use by --act
  StatusLayout status;
  size_t obs_dim = 0;
  size_t action_dim = 0;
  std::vector<std::string> warnings;  // e.g. a bound message with a CRC signal but no --e2e
};

struct BindingFlags {
  std::vector<std::string> obs, act, e2e;
  std::string status;
};

// Throws ToolError naming the flag item and the DBC place: a signal not in the DBC (or in
// several messages, or multiplexed), a count other than the plant's dimensions, a message both
// sent and received, --status on a bound message or without FLIPNET_State, --e2e on a message no
// --obs/--act signal uses (or twice, or overlapping a bound signal).
BusBinding make_bus_binding(const DbcDatabase& db, const BindingFlags& flags,
                            const sim::Plant& plant);

}  // namespace flipnet::tools::plant

// --can's view of the blob: its CAN binding (refused with a hint when the blob has none), the
// trigger message the probe sends last, by DBC name or id, and the sensor messages it sends.
// Throws ToolError.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ports/linux/loaded_policy.h"
#include "runtime/can/io_binding.h"
#include "tools/can_peer/sensor_frames.h"

namespace flipnet::tools::latency {

can::IoBinding load_binding(const linux_port::LoadedPolicy& loaded, const std::string& path);

// --trigger as a DBC name or an id (0x100); "" gives the binding's last received message.
uint32_t resolve_trigger(const std::string& text, const can::IoBinding& binding);

// The binding's receive messages with their signals and E2E, `trigger` (a receive message) last:
// the ECU starts its cycle on it.
std::vector<BusMessage> sensor_messages(const can::IoBinding& binding, uint32_t trigger);

}  // namespace flipnet::tools::latency

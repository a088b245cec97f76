// --can's view of the blob: its CAN binding (refused with a hint when the blob has none) and the
// trigger message the probe sends last, by DBC name or id. Throws ToolError.
#pragma once

#include <string>

#include "ports/linux/loaded_policy.h"
#include "runtime/can/io_binding.h"

namespace flipnet::tools::latency {

can::IoBinding load_binding(const linux_port::LoadedPolicy& loaded, const std::string& path);

// --trigger as a DBC name or an id (0x100); "" gives the binding's last received message.
uint32_t resolve_trigger(const std::string& text, const can::IoBinding& binding);

}  // namespace flipnet::tools::latency

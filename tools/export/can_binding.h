// DBC + --obs/--act/--e2e/--rx-timeout-ms -> the blob's CAN binding (IoPlan), so the ECU never
// parses text. Every refusal names the flag item and the DBC file and line: an unknown, ambiguous
// or multiplexed signal (can_bound_signal.h), a message both received and sent, a receive
// message with no cycle time and no --rx-timeout-ms (MESSAGE:MS or the default MS), E2E problems
// (can_e2e_binding.h).
// docs/exporter.md states each rule.
#pragma once

#include <cstdint>

#include "tools/can_binding/can_binding_flags.h"
#include "tools/dbc/dbc_model.h"
#include "tools/export/io_plan.h"

namespace flipnet::tools {

// Receive timeout when --rx-timeout-ms MESSAGE:MS does not give one: this many DBC cycle times
// (the default --rx-timeout-ms MS is only for messages without a cycle time).
constexpr uint32_t kCyclesPerRxTimeout = 3;

IoPlan plan_can_binding(const DbcDatabase& db, const CanBindingFlags& flags, uint32_t obs_dim,
                        uint32_t action_dim);

}  // namespace flipnet::tools

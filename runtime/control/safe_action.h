// The action sent whenever the loop cannot vouch for the policy's: in INIT, WARMUP and DEGRADED,
// on a deadline miss, and last at shutdown. What is safe belongs to the actuator's contract, so
// the user chooses (flipnet-ecu --safe-action): zero, hold the last policy action sent (zero until
// there is one), or fixed values. Fixed values are checked against the action signals' ranges
// when the loop starts, so the safe action itself is never clamped on the way out.
#pragma once

#include <cstdint>

#include "runtime/can/io_section_format.h"
#include "runtime/span.h"

namespace flipnet::control {

enum class SafeActionKind : uint8_t { kZero, kHold, kFixed };

struct SafeAction {
  SafeActionKind kind = SafeActionKind::kZero;
  uint32_t count = 0;                      // kFixed: values given, must equal action_dim
  float values[blob::kMaxIoSignals] = {};  // kFixed
};

// Writes the safe action (out.size values). `last_policy_action` is what kHold repeats; pass an
// empty span when no policy action has gone out yet.
void fill_safe_action(const SafeAction& safe, Span<const float> last_policy_action,
                      Span<float> out);

}  // namespace flipnet::control

// The status frame the loop sends every cycle (flipnet-ecu --status-id): classic CAN, 8 bytes,
// every field unsigned Intel, the layout of the FLIPNET_Status message in the models' DBC files
// (docs/ecu.md, "Status frame"):
//   bits  0-3  state (EcuState)             bits  4-5  bus state (0 active .. 3 bus-off)
//   bits  8-15 alive counter, +1 per frame   bits 16-31 deadline misses
//   bits 32-47 stale-input cycles            bits 48-55 E2E rejections
//   bits 56-63 drops (kernel RX drops + TX drops)
// Counters saturate at their field's maximum instead of wrapping, so a receiver never reads a
// large count as a small one; the exact figures are in the loop's summary.
#pragma once

#include <cstdint>

#include "runtime/can/can_frame.h"
#include "runtime/control/ecu_state.h"

namespace flipnet::control {

constexpr uint8_t kStatusFrameLength = 8;

struct StatusReport {
  EcuState state = EcuState::kInit;
  uint8_t bus_state = 0;  // 0 error-active, 1 error-warning, 2 error-passive, 3 bus-off
  uint8_t alive = 0;
  uint64_t deadline_misses = 0;
  uint64_t stale_cycles = 0;
  uint64_t e2e_rejections = 0;
  uint64_t drops = 0;
};

// `id` must be a valid identifier for `extended` (checked when the loop starts).
can::CanFrame make_status_frame(const StatusReport& report, uint32_t id, bool extended);

// The fields back from a frame's payload (counters as saturated on the bus); false when the
// frame is not 8 bytes long.
bool read_status_frame(const can::CanFrame& frame, StatusReport* out);

}  // namespace flipnet::control

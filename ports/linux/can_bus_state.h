// The CAN controller's state as its error frames tell it (CAN_RAW_ERR_FILTER), with a counter for
// every error class and state change, and the last TX/RX error counters. Pure decoding: no OS
// call, so the host tests feed it constructed frames.
#pragma once

#include <cstddef>
#include <cstdint>

namespace flipnet::linux_port {

// ISO 11898-1 fault confinement: active below 96 errors, warning from 96, passive from 128,
// bus-off above 255 transmit errors (the node no longer takes part in the bus).
enum class CanBusState : uint8_t { kErrorActive, kErrorWarning, kErrorPassive, kBusOff };

const char* can_bus_state_name(CanBusState state);  // "error-active", ..., "bus-off"

struct CanBusCounters {
  uint32_t error_frames = 0;
  // State changes, by the state entered.
  uint32_t active_entries = 0;  // back to error-active (CAN_ERR_CRTL_ACTIVE or a restart)
  uint32_t warning_entries = 0;
  uint32_t passive_entries = 0;
  uint32_t bus_off_entries = 0;
  uint32_t restarts = 0;  // CAN_ERR_RESTARTED: the controller came back from bus-off
  // Error classes (a frame may carry several).
  uint32_t tx_timeouts = 0;
  uint32_t lost_arbitrations = 0;
  uint32_t controller_problems = 0;
  uint32_t controller_rx_overflows = 0;
  uint32_t controller_tx_overflows = 0;
  uint32_t protocol_violations = 0;
  uint32_t transceiver_problems = 0;
  uint32_t missing_acks = 0;
  uint32_t bus_errors = 0;
  // The last error counters a frame reported (CAN_ERR_CNT, data[6] and data[7]).
  uint8_t tx_error_counter = 0;
  uint8_t rx_error_counter = 0;
  bool error_counters_known = false;
};

class CanBusStateTracker {
 public:
  // One error frame: `can_id` with CAN_ERR_FLAG and the class bits, `data` its 8 bytes (a shorter
  // frame reads as zeros beyond `length`). Frames without CAN_ERR_FLAG are ignored.
  void apply_error_frame(uint32_t can_id, const uint8_t* data, size_t length);

  CanBusState state() const { return state_; }
  const CanBusCounters& counters() const { return counters_; }

 private:
  void enter(CanBusState next);

  CanBusState state_ = CanBusState::kErrorActive;
  CanBusCounters counters_;
};

}  // namespace flipnet::linux_port

#include "ports/linux/can_bus_state.h"

#include <linux/can.h>
#include <linux/can/error.h>

namespace flipnet::linux_port {

const char* can_bus_state_name(CanBusState state) {
  switch (state) {
    case CanBusState::kErrorActive:
      return "error-active";
    case CanBusState::kErrorWarning:
      return "error-warning";
    case CanBusState::kErrorPassive:
      return "error-passive";
    case CanBusState::kBusOff:
      return "bus-off";
  }
  return "unknown";
}

void CanBusStateTracker::enter(CanBusState next) {
  if (next == state_) return;
  state_ = next;
  switch (next) {
    case CanBusState::kErrorActive:
      ++counters_.active_entries;
      break;
    case CanBusState::kErrorWarning:
      ++counters_.warning_entries;
      break;
    case CanBusState::kErrorPassive:
      ++counters_.passive_entries;
      break;
    case CanBusState::kBusOff:
      ++counters_.bus_off_entries;
      break;
  }
}

void CanBusStateTracker::apply_error_frame(uint32_t can_id, const uint8_t* data, size_t length) {
  if ((can_id & CAN_ERR_FLAG) == 0) return;
  uint8_t bytes[CAN_ERR_DLC] = {};
  for (size_t i = 0; i < length && i < CAN_ERR_DLC; ++i) bytes[i] = data[i];
  const uint32_t classes = can_id & CAN_ERR_MASK;
  CanBusCounters& c = counters_;
  ++c.error_frames;
  if (classes & CAN_ERR_TX_TIMEOUT) ++c.tx_timeouts;
  if (classes & CAN_ERR_LOSTARB) ++c.lost_arbitrations;
  if (classes & CAN_ERR_PROT) ++c.protocol_violations;
  if (classes & CAN_ERR_TRX) ++c.transceiver_problems;
  if (classes & CAN_ERR_ACK) ++c.missing_acks;
  if (classes & CAN_ERR_BUSERROR) ++c.bus_errors;
  if (classes & CAN_ERR_CNT) {
    c.tx_error_counter = bytes[6];
    c.rx_error_counter = bytes[7];
    c.error_counters_known = true;
  }
  // The kernel's can_change_state() reports the state now reached in data[1] (the higher of the
  // TX and RX sides), so a CRTL frame also says when the controller went back down a level.
  if (classes & CAN_ERR_CRTL) {
    ++c.controller_problems;
    const uint8_t crtl = bytes[1];
    if (crtl & CAN_ERR_CRTL_RX_OVERFLOW) ++c.controller_rx_overflows;
    if (crtl & CAN_ERR_CRTL_TX_OVERFLOW) ++c.controller_tx_overflows;
    if (crtl & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) {
      enter(CanBusState::kErrorPassive);
    } else if (crtl & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) {
      enter(CanBusState::kErrorWarning);
    } else if (crtl & CAN_ERR_CRTL_ACTIVE) {
      enter(CanBusState::kErrorActive);
    }
  }
  // A restart (manual or restart-ms) brings a bus-off controller back to error-active; bus-off in
  // the same frame wins, as the controller is off again.
  if (classes & CAN_ERR_RESTARTED) {
    ++c.restarts;
    enter(CanBusState::kErrorActive);
  }
  if (classes & CAN_ERR_BUSOFF) enter(CanBusState::kBusOff);
}

}  // namespace flipnet::linux_port

// The bus-state decoder on constructed error frames, as the kernel's can_change_state(),
// can_bus_off() and can_restart() build them: states, their order, counters and error counts.
#include <linux/can.h>
#include <linux/can/error.h>

#include <catch2/catch.hpp>

#include "ports/linux/can_bus_state.h"

using flipnet::linux_port::can_bus_state_name;
using flipnet::linux_port::CanBusState;
using flipnet::linux_port::CanBusStateTracker;

namespace {

void apply(CanBusStateTracker& tracker, uint32_t classes, uint8_t crtl = 0, uint8_t tec = 0,
           uint8_t rec = 0) {
  const uint8_t data[8] = {0, crtl, 0, 0, 0, 0, tec, rec};
  tracker.apply_error_frame(CAN_ERR_FLAG | classes, data, sizeof data);
}

}  // namespace

TEST_CASE("controller frames walk the states up and back down, counting each entry") {
  CanBusStateTracker t;
  CHECK(t.state() == CanBusState::kErrorActive);
  apply(t, CAN_ERR_CRTL | CAN_ERR_CNT, CAN_ERR_CRTL_RX_WARNING, 10, 97);
  CHECK(t.state() == CanBusState::kErrorWarning);
  CHECK(t.counters().rx_error_counter == 97);
  CHECK(t.counters().tx_error_counter == 10);
  CHECK(t.counters().error_counters_known);
  apply(t, CAN_ERR_CRTL | CAN_ERR_CNT, CAN_ERR_CRTL_TX_PASSIVE, 130, 0);
  CHECK(t.state() == CanBusState::kErrorPassive);
  apply(t, CAN_ERR_CRTL, CAN_ERR_CRTL_TX_WARNING);  // back down a level
  CHECK(t.state() == CanBusState::kErrorWarning);
  apply(t, CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE);
  CHECK(t.state() == CanBusState::kErrorActive);
  const auto& c = t.counters();
  CHECK(c.warning_entries == 2);
  CHECK(c.passive_entries == 1);
  CHECK(c.active_entries == 1);
  CHECK(c.controller_problems == 4);
  CHECK(c.error_frames == 4);
}

TEST_CASE("passive outranks warning when one frame carries both sides") {
  CanBusStateTracker t;
  apply(t, CAN_ERR_CRTL, CAN_ERR_CRTL_TX_WARNING | CAN_ERR_CRTL_RX_PASSIVE);
  CHECK(t.state() == CanBusState::kErrorPassive);
  CHECK(t.counters().warning_entries == 0);
}

TEST_CASE("bus-off holds until a restart, and bus-off wins within one frame") {
  CanBusStateTracker t;
  apply(t, CAN_ERR_BUSOFF);
  CHECK(t.state() == CanBusState::kBusOff);
  apply(t, CAN_ERR_PROT | CAN_ERR_ACK);
  CHECK(t.state() == CanBusState::kBusOff);
  apply(t, CAN_ERR_RESTARTED);
  CHECK(t.state() == CanBusState::kErrorActive);
  CHECK(t.counters().restarts == 1);
  apply(t, CAN_ERR_RESTARTED | CAN_ERR_BUSOFF);
  CHECK(t.state() == CanBusState::kBusOff);
  CHECK(t.counters().bus_off_entries == 2);
  CHECK(t.counters().restarts == 2);
}

TEST_CASE("every error class is counted, overflows too, without changing the state") {
  CanBusStateTracker t;
  apply(t, CAN_ERR_TX_TIMEOUT | CAN_ERR_LOSTARB | CAN_ERR_PROT | CAN_ERR_TRX | CAN_ERR_ACK |
               CAN_ERR_BUSERROR);
  apply(t, CAN_ERR_CRTL, CAN_ERR_CRTL_RX_OVERFLOW | CAN_ERR_CRTL_TX_OVERFLOW);
  const auto& c = t.counters();
  CHECK(t.state() == CanBusState::kErrorActive);
  CHECK(c.tx_timeouts == 1);
  CHECK(c.lost_arbitrations == 1);
  CHECK(c.protocol_violations == 1);
  CHECK(c.transceiver_problems == 1);
  CHECK(c.missing_acks == 1);
  CHECK(c.bus_errors == 1);
  CHECK(c.controller_rx_overflows == 1);
  CHECK(c.controller_tx_overflows == 1);
  CHECK(c.error_frames == 2);
  CHECK_FALSE(c.error_counters_known);
}

TEST_CASE("a data frame is ignored and a short error frame reads as zeros") {
  CanBusStateTracker t;
  const uint8_t data[8] = {0, CAN_ERR_CRTL_TX_PASSIVE, 0, 0, 0, 0, 0, 0};
  t.apply_error_frame(CAN_ERR_CRTL, data, 8);  // no CAN_ERR_FLAG: a data frame with id 4
  CHECK(t.counters().error_frames == 0);
  t.apply_error_frame(CAN_ERR_FLAG | CAN_ERR_CRTL | CAN_ERR_CNT, data, 1);  // data[1] missing
  CHECK(t.state() == CanBusState::kErrorActive);
  CHECK(t.counters().tx_error_counter == 0);
  CHECK(t.counters().error_frames == 1);
}

TEST_CASE("bus states have names") {
  CHECK(std::string(can_bus_state_name(CanBusState::kErrorActive)) == "error-active");
  CHECK(std::string(can_bus_state_name(CanBusState::kErrorWarning)) == "error-warning");
  CHECK(std::string(can_bus_state_name(CanBusState::kErrorPassive)) == "error-passive");
  CHECK(std::string(can_bus_state_name(CanBusState::kBusOff)) == "bus-off");
}

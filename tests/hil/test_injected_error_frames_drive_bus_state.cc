// Error frames on a real socket: vcan has no controller, but the kernel lets a raw socket send
// CAN_ERR_FLAG frames, so cansend injects what a controller driver would report (warning,
// passive, bus-off, restart) and the port must decode them into its bus state; a socket that
// did not subscribe (CAN_RAW_ERR_FILTER 0) and the unsubscribed bus-error class see nothing.
#include <catch2/catch.hpp>
#include <string>

#include "tests/hil/bench_interfaces.h"
#include "tests/hil/peer_process.h"
#include "tests/hil/port_helpers.h"

namespace flipnet::linux_port::testing {
namespace {

using linux_port::CanBusState;

// Sends one error frame with cansend and drains until the port counted it.
void inject(CanSocket& port, const std::string& text) {
  INFO("cansend " << text);
  const uint64_t before = port.counters().rx_error_frames;
  REQUIRE(run_peer({"cansend", fd_interface(), text}, 10000) == 0);
  ReceivedCanFrame out[8];
  for (int i = 0; i < 500 && port.counters().rx_error_frames == before; ++i) {
    REQUIRE(port.receive({out, 8}).frames == 0);  // error frames are never data
    const timespec wait{0, 10000000};
    nanosleep(&wait, nullptr);
  }
  REQUIRE(port.counters().rx_error_frames == before + 1);
}

}  // namespace

TEST_CASE("injected error frames drive the bus state: warning, passive, bus-off, restart",
          "[faults]") {
  PortOptions unsubscribed;
  unsubscribed.error_classes = 0;
  auto deaf = open_port(fd_interface(), unsubscribed);
  auto port = open_port(fd_interface(), {});
  CHECK(port->bus_state().state() == CanBusState::kErrorActive);
  // CRTL | CNT, data[1] TX warning, TEC 96 (0x60), REC 16.
  inject(*port, "20000204#0008000000006010");
  CHECK(port->bus_state().state() == CanBusState::kErrorWarning);
  CHECK(port->bus_state().counters().tx_error_counter == 96);
  inject(*port, "20000204#0020000000008010");  // TX passive, TEC 128
  CHECK(port->bus_state().state() == CanBusState::kErrorPassive);
  inject(*port, "20000040#0000000000000000");  // bus-off
  CHECK(port->bus_state().state() == CanBusState::kBusOff);
  inject(*port, "20000100#0000000000000000");  // restarted
  CHECK(port->bus_state().state() == CanBusState::kErrorActive);
  const auto& c = port->bus_state().counters();
  CHECK(c.warning_entries == 1);
  CHECK(c.passive_entries == 1);
  CHECK(c.bus_off_entries == 1);
  CHECK(c.restarts == 1);
  CHECK(c.active_entries == 1);
  CHECK(c.error_frames == 4);
  // CAN_ERR_BUSERROR is not in the default mask; an ACK error is.
  REQUIRE(run_peer({"cansend", fd_interface(), "20000080#0000000000000000"}, 10000) == 0);
  inject(*port, "20000020#0000000000000000");
  CHECK(port->bus_state().counters().bus_errors == 0);
  CHECK(port->bus_state().counters().missing_acks == 1);
  ReceivedCanFrame out[8];
  CHECK(deaf->receive({out, 8}).frames == 0);
  CHECK(deaf->counters().rx_error_frames == 0);
  CHECK(port->counters().rx_frames == 0);
}

}  // namespace flipnet::linux_port::testing

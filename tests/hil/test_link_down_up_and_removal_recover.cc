// Link events on a real interface: down then up (ENETDOWN counted once per event on the send
// and the receive side, the socket stays bound and works again), and removed then created again
// (ENODEV; the port binds again by name, filters and FD included). Every call returns a status,
// none stops the loop, and none of these paths touches the heap.
#include <catch2/catch.hpp>
#include <string>

#include "tests/hil/bench_interfaces.h"
#include "tests/hil/peer_process.h"
#include "tests/hil/port_helpers.h"
#include "tests/support/allocation_counter.h"

namespace flipnet::linux_port::testing {
namespace {

using flipnet::testing::start_counting_allocations;
using flipnet::testing::stop_counting_allocations;
using linux_port::CanIoStatus;
using linux_port::CanLinkState;

int ip(const std::string& arguments) {
  return run_peer({"sh", "-c", "ip " + arguments}, 10000);
}

}  // namespace

TEST_CASE("interface down then up: counted, reported every call, and working again", "[faults]") {
  const std::string iface = fd_interface();
  PortOptions options;
  options.rx_ids = {{0x123, false}};
  auto sender = open_port(iface.c_str(), {});
  auto listener = open_port(iface.c_str(), options);
  const can::CanFrame frame = make_frame(0x321, false, false, {9});
  ReceivedCanFrame out[8];
  size_t allocations = 0;

  REQUIRE(ip("link set dev " + iface + " down") == 0);
  start_counting_allocations();
  const CanIoStatus send_down = sender->send(frame);
  const CanIoStatus send_down_again = sender->send(frame);
  const CanIoStatus receive_down = listener->receive({out, 8}).status;
  const CanIoStatus receive_down_again = listener->receive({out, 8}).status;
  allocations += stop_counting_allocations();
  CHECK(send_down == CanIoStatus::kLinkDown);
  CHECK(send_down_again == CanIoStatus::kLinkDown);
  CHECK(receive_down == CanIoStatus::kLinkDown);        // ENETDOWN, reported once by the kernel
  CHECK(receive_down_again == CanIoStatus::kLinkDown);  // still down: the port remembers
  CHECK(sender->link_state() == CanLinkState::kDown);
  CHECK(sender->counters().link_down_events == 1);
  CHECK(sender->counters().tx_dropped_link_down == 2);
  CHECK(listener->counters().link_down_events == 1);

  REQUIRE(ip("link set dev " + iface + " up") == 0);
  start_counting_allocations();
  const CanIoStatus send_up = sender->send(frame);
  const CanIoStatus receive_up = listener->receive({out, 8}).status;
  allocations += stop_counting_allocations();
  CHECK(send_up == CanIoStatus::kOk);
  CHECK(receive_up == CanIoStatus::kOk);
  CHECK(sender->counters().link_up_events == 1);
  CHECK(listener->counters().link_up_events == 1);
  REQUIRE(run_peer({"cansend", iface, "123#AA"}, 10000) == 0);
  const auto frames = receive_frames(*listener, 1, 10000);
  REQUIRE(frames.size() == 1);
  CHECK(frames[0].frame.data[0] == 0xAA);
  CHECK(sender->counters().unexpected_errors + listener->counters().unexpected_errors == 0);
  CHECK(allocations == 0);
}

TEST_CASE("interface removed and created again: the port binds again with its filters",
          "[faults]") {
  const std::string iface = fd_interface();
  PortOptions options;
  options.rx_ids = {{0x123, false}};
  auto port = open_port(iface.c_str(), options);
  const can::CanFrame frame = make_frame(0x321, false, true, {9});
  ReceivedCanFrame out[8];
  size_t allocations = 0;

  REQUIRE(ip("link del dev " + iface) == 0);
  start_counting_allocations();
  const CanIoStatus receive_gone = port->receive({out, 8}).status;
  const CanIoStatus send_gone = port->send(frame);
  allocations += stop_counting_allocations();
  CHECK(receive_gone == CanIoStatus::kInterfaceGone);
  CHECK(send_gone == CanIoStatus::kInterfaceGone);
  CHECK(port->link_state() == CanLinkState::kGone);
  CHECK(port->counters().interface_lost_events == 1);

  REQUIRE(ip("link add dev " + iface + " type vcan") == 0);
  REQUIRE(ip("link set dev " + iface + " mtu 72") == 0);
  REQUIRE(ip("link set dev " + iface + " up") == 0);
  start_counting_allocations();
  const CanIoStatus receive_back = port->receive({out, 8}).status;
  const CanIoStatus send_back = port->send(frame);
  allocations += stop_counting_allocations();
  CHECK(receive_back == CanIoStatus::kOk);
  CHECK(send_back == CanIoStatus::kOk);
  CHECK(port->link_state() == CanLinkState::kUp);
  CHECK(port->counters().reattachments == 1);
  CHECK(port->fd_enabled());
  REQUIRE(run_peer({"cansend", iface, "124#CC"}, 10000) == 0);
  REQUIRE(run_peer({"cansend", iface, "123#BB"}, 10000) == 0);
  const auto frames = receive_frames(*port, 1, 10000);
  REQUIRE(frames.size() == 1);
  CHECK(frames[0].frame.id == 0x123);  // 0x124 stayed out: the filter is back
  CHECK(port->receive({out, 8}).frames == 0);
  CHECK(port->counters().unexpected_errors == 0);
  CHECK(allocations == 0);
}

}  // namespace flipnet::linux_port::testing

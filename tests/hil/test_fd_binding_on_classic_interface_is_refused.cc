// What open() and send() refuse, on real interfaces: an FD binding on the classic interface (with
// a message naming it), a missing or non-CAN interface, FD frames on a classic socket and frames
// with invalid ids or lengths. A classic binding on the classic interface works.
#include <catch2/catch.hpp>
#include <string>

#include "tests/hil/bench_interfaces.h"
#include "tests/hil/port_helpers.h"

namespace flipnet::linux_port::testing {
namespace {

using linux_port::CanIoStatus;
using linux_port::CanPortErrorCode;

linux_port::CanPortError try_open(CanSocket& port, const char* iface, bool needs_fd) {
  CanSocketConfig config;
  config.interface = iface;
  config.needs_fd = needs_fd;
  return port.open(config);
}

std::string message_of(const linux_port::CanPortError& error) {
  char text[256];
  return linux_port::format_can_port_error(error, text, sizeof text);
}

}  // namespace

TEST_CASE("an FD binding on the classic interface is refused with a message naming it",
          "[frames]") {
  CanSocket port;
  const auto error = try_open(port, classic_interface(), true);
  CHECK(error.code == CanPortErrorCode::kFdOnClassicInterface);
  const std::string message = message_of(error);
  INFO(message);
  CHECK(message.find(classic_interface()) == 0);
  CHECK(message.find("classic CAN (MTU 16") != std::string::npos);
  CHECK_FALSE(port.is_open());
}

TEST_CASE("a classic binding on the classic interface sends classic frames and refuses FD ones",
          "[frames]") {
  auto classic = open_port(classic_interface(), {});
  CHECK_FALSE(classic->fd_enabled());
  CHECK(classic->send(make_frame(0x123, false, true, {1, 2})) == CanIoStatus::kRefused);
  CHECK(classic->send(make_frame(0x123, false, false, {1, 2})) == CanIoStatus::kOk);
  auto fd = open_port(fd_interface(), {});
  CHECK(fd->fd_enabled());
  CHECK(classic->counters().tx_refused == 1);
}

TEST_CASE("invalid frames are refused before the kernel sees them", "[frames]") {
  auto port = open_port(fd_interface(), {});
  CHECK(port->send(make_frame(0x800, false, false, {1})) == CanIoStatus::kRefused);
  CHECK(port->send(make_frame(0x20000000, true, false, {1})) == CanIoStatus::kRefused);
  can::CanFrame nine = make_frame(0x123, false, false, counting_bytes(8, 0));
  nine.length = 9;
  CHECK(port->send(nine) == CanIoStatus::kRefused);
  CHECK(port->send(make_frame(0x123, false, true, counting_bytes(10, 0))) == CanIoStatus::kRefused);
  CHECK(port->counters().tx_refused == 4);
  CHECK(port->counters().tx_frames == 0);
}

TEST_CASE("a missing or non-CAN interface is refused by name", "[frames]") {
  CanSocket port;
  auto error = try_open(port, "nocan9", false);
  CHECK(error.code == CanPortErrorCode::kNoSuchInterface);
  CHECK(message_of(error).find("nocan9: no such network interface") == 0);
  error = try_open(port, "lo", false);
  CHECK(error.code == CanPortErrorCode::kNotCanInterface);
  CHECK(message_of(error).find("lo: not a CAN interface") == 0);
}

}  // namespace flipnet::linux_port::testing

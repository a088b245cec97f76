// Every refusal of open() is a line that names the interface and says what to do; on a host
// without CAN (this machine, CI) open() fails with kNoCanSupport, on one with CAN an unknown
// interface fails with kNoSuchInterface: both name it, neither throws nor crashes.
#include <catch2/catch.hpp>
#include <string>

#include "ports/linux/can_port_error.h"
#include "ports/linux/can_socket.h"

using flipnet::linux_port::CanPortError;
using flipnet::linux_port::CanPortErrorCode;
using flipnet::linux_port::CanSocket;
using flipnet::linux_port::CanSocketConfig;
using flipnet::linux_port::format_can_port_error;
using flipnet::linux_port::make_can_port_error;

namespace {

std::string text(const CanPortError& error) {
  char buffer[256];
  return format_can_port_error(error, buffer, sizeof buffer);
}

}  // namespace

TEST_CASE("an FD binding on a classic interface is a message naming it and the fix") {
  const auto error =
      make_can_port_error(CanPortErrorCode::kFdOnClassicInterface, "can1", 0, "", 16);
  CHECK(text(error) ==
        "can1: the binding needs CAN FD but the interface is classic CAN (MTU 16; CAN FD needs "
        "MTU 72: ip link set can1 mtu 72)");
}

TEST_CASE("a failed socket call names the interface, the call and the errno text") {
  const auto error = make_can_port_error(CanPortErrorCode::kSocketCall, "vcan0", ENETDOWN, "bind");
  CHECK(text(error) == "vcan0: bind failed: Network is down");
  CHECK(std::string(flipnet::linux_port::errno_text(123456)) == "unknown errno");
}

TEST_CASE("opening a CAN socket on an interface that is not there names it") {
  CanSocket port;
  CanSocketConfig config;
  config.interface = "nocan9";
  const CanPortError error = port.open(config);
  CHECK_FALSE(error.ok());
  CHECK((error.code == CanPortErrorCode::kNoCanSupport ||
         error.code == CanPortErrorCode::kNoSuchInterface));
  CHECK(text(error).rfind("nocan9: ", 0) == 0);
  CHECK_FALSE(port.is_open());
}

TEST_CASE("bad names and bad ids are refused before any socket is opened") {
  CanSocket port;
  CanSocketConfig config;
  config.interface = "a-name-far-too-long-for-ifnamsiz";
  CHECK(port.open(config).code == CanPortErrorCode::kBadInterfaceName);
  config.interface = "";
  CHECK(port.open(config).code == CanPortErrorCode::kBadInterfaceName);
  const flipnet::linux_port::CanRxId ids[] = {{0x800, false}};
  config.interface = "can0";
  config.rx_ids = {ids, 1};
  const CanPortError error = port.open(config);
  CHECK(error.code == CanPortErrorCode::kBadFilterId);
  CHECK(text(error) == "can0: receive id 0x800 does not fit 11 bits");
}

TEST_CASE("a closed socket's calls report failure instead of touching a descriptor") {
  CanSocket port;
  flipnet::linux_port::ReceivedCanFrame out[2];
  CHECK(port.receive({out, 2}).status == flipnet::linux_port::CanIoStatus::kFailed);
  flipnet::can::CanFrame frame{};
  CHECK(port.send(frame) == flipnet::linux_port::CanIoStatus::kFailed);
}

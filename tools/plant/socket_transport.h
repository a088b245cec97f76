// FrameTransport over a SocketCAN CAN_RAW socket (ports/linux CanSocket), receiving only the
// actuator and status ids. receive() waits in ppoll on the socket, so the plant answers a frame
// as soon as the kernel has it, and never spins.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "ports/linux/can_socket.h"
#include "tools/plant/bus_binding.h"
#include "tools/plant/frame_transport.h"

namespace flipnet::tools::plant {

class SocketTransport : public FrameTransport {
 public:
  // Opens `interface` (FD when a bound message is FD). Throws ToolError naming the interface.
  SocketTransport(const std::string& interface, const BusBinding& binding);

  void send(const can::CanFrame& frame) override;
  std::optional<can::CanFrame> receive(int64_t deadline_ns) override;
  int64_t now_ns() override;

  const linux_port::CanSocket& socket() const { return socket_; }

 private:
  std::string interface_;
  linux_port::CanSocket socket_;
  std::deque<can::CanFrame> pending_;
};

}  // namespace flipnet::tools::plant

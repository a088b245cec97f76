// How the plant reaches the bus: the SocketCAN socket in flipnet-plant, a fake ECU in the tests.
// Time comes from the transport too, so a fake can run the ECU's timeouts on a simulated clock
// and no test has to sleep.
#pragma once

#include <cstdint>
#include <optional>

#include "runtime/can/can_frame.h"

namespace flipnet::tools::plant {

class FrameTransport {
 public:
  virtual ~FrameTransport() = default;

  // Queues one frame. Throws ToolError when the bus refuses it (link down, queue full).
  virtual void send(const can::CanFrame& frame) = 0;
  // The next received frame, waiting until `deadline_ns` at most (a deadline in the past only
  // takes what is already queued); nullopt once the deadline has passed with nothing.
  virtual std::optional<can::CanFrame> receive(int64_t deadline_ns) = 0;
  // The transport's monotonic clock, in nanoseconds.
  virtual int64_t now_ns() = 0;
};

}  // namespace flipnet::tools::plant

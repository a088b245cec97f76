// What the control loop needs from a CAN port and a clock, as interfaces, so the loop itself
// touches no OS: ports/linux implements them over SocketCAN and CLOCK_MONOTONIC, the tests with a
// fake bus and an injected clock. Every call must return without blocking.
#pragma once

#include <cstddef>
#include <cstdint>

#include "runtime/can/can_frame.h"
#include "runtime/span.h"

namespace flipnet::control {

struct ReceivedFrame {
  can::CanFrame frame{};
  int64_t received_ns = 0;  // arrival on the loop's clock (kernel stamp, when there is one)
};

struct TransportHealth {
  uint8_t bus_state = 0;  // 0 error-active, 1 error-warning, 2 error-passive, 3 bus-off
  bool link_up = true;    // false: interface down or gone
  uint64_t rx_frames = 0;
  uint64_t rx_dropped = 0;  // frames the receive path lost (kernel queue overflow)
  uint64_t tx_frames = 0;
  uint64_t tx_dropped = 0;  // frames not queued (buffer full, link down, ...)
};

// The destructors are protected and not virtual: the loop never owns or deletes its port, and
// a virtual one would pull operator delete into the runtime.
class CanTransport {
 public:
  // Up to out.size queued frames; *more is true when the bound was reached (more may wait).
  virtual size_t receive(Span<ReceivedFrame> out, bool* more) = 0;
  // Queues one frame; false when it was dropped (the health counters say why).
  virtual bool send(const can::CanFrame& frame) = 0;
  virtual TransportHealth health() const = 0;

 protected:
  ~CanTransport() = default;
};

class Clock {
 public:
  virtual int64_t now_ns() = 0;  // monotonic

 protected:
  ~Clock() = default;
};

}  // namespace flipnet::control

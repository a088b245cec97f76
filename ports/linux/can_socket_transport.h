// The control loop's CanTransport over a CanSocket: frames with their kernel arrival time on
// CLOCK_MONOTONIC, the socket's counters and bus state as TransportHealth. No heap, no blocking.
#pragma once

#include <cstddef>

#include "ports/linux/can_socket.h"
#include "runtime/control/can_transport.h"

namespace flipnet::linux_port {

// NOLINTNEXTLINE(cppcoreguidelines-virtual-class-destructor): final, base dtor protected
class CanSocketTransport final : public control::CanTransport {
 public:
  explicit CanSocketTransport(CanSocket& socket) : socket_(socket) {}

  size_t receive(Span<control::ReceivedFrame> out, bool* more) override;
  bool send(const can::CanFrame& frame) override;
  control::TransportHealth health() const override;

 private:
  static constexpr size_t kBatch = 16;
  CanSocket& socket_;
  ReceivedCanFrame batch_[kBatch] = {};
};

}  // namespace flipnet::linux_port

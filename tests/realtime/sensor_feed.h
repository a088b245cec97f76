// A CAN transport that stands in for the SocketCAN port (this kernel has no CAN; the port's own
// I/O is proven heap-free on the bus in tests/hil/test_port_io_allocates_nothing.cc): every
// drain finds one fresh, valid frame of each message the blob receives, E2E-protected where the
// binding says so and stamped now on CLOCK_MONOTONIC, so the loop runs the policy every cycle.
// `hook` (the counters' own tests) runs inside each drain, on the loop's thread. The feed itself
// allocates nothing.
#pragma once

#include <cstddef>
#include <cstdint>

#include "runtime/can/io_binding.h"
#include "runtime/control/can_transport.h"

namespace flipnet::tools::ecu::testing {

class SensorFeed final : public control::CanTransport {
 public:
  explicit SensorFeed(const can::IoBinding& binding) : binding_(binding) {}

  size_t receive(Span<control::ReceivedFrame> out, bool* more) override;
  bool send(const can::CanFrame& frame) override;
  control::TransportHealth health() const override { return health_; }

  void (*hook)(uint64_t receive_call, void* context) = nullptr;
  void* hook_context = nullptr;

 private:
  void fill(uint32_t message, control::ReceivedFrame* out);

  const can::IoBinding& binding_;
  control::TransportHealth health_;
  uint64_t receive_calls_ = 0;
  uint8_t counters_[blob::kMaxIoMessages] = {};  // E2E counter per message
};

}  // namespace flipnet::tools::ecu::testing

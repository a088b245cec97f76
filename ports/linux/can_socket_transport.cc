#include "ports/linux/can_socket_transport.h"

namespace flipnet::linux_port {

size_t CanSocketTransport::receive(Span<control::ReceivedFrame> out, bool* more) {
  const size_t limit = out.size < kBatch ? out.size : kBatch;
  const CanReceiveResult result = socket_.receive({batch_, limit});
  for (size_t i = 0; i < result.frames; ++i) {
    out[i].frame = batch_[i].frame;
    out[i].received_ns = batch_[i].monotonic_ns;
  }
  *more = result.bound_reached;
  return result.frames;
}

bool CanSocketTransport::send(const can::CanFrame& frame) {
  return socket_.send(frame) == CanIoStatus::kOk;
}

control::TransportHealth CanSocketTransport::health() const {
  control::TransportHealth health;
  health.bus_state = static_cast<uint8_t>(socket_.bus_state().state());
  health.link_up = socket_.link_state() == CanLinkState::kUp;
  const CanSocketCounters& c = socket_.counters();
  health.rx_frames = c.rx_frames;
  health.rx_dropped = c.rx_kernel_drops;
  health.tx_frames = c.tx_frames;
  health.tx_dropped = c.tx_dropped_no_buffer + c.tx_dropped_would_block + c.tx_dropped_link_down +
                      c.tx_dropped_interface_gone + c.tx_refused;
  return health;
}

}  // namespace flipnet::linux_port

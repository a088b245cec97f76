#include "tools/plant/socket_transport.h"

#include <poll.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "ports/linux/monotonic_clock.h"
#include "tools/common/tool_error.h"
#include "tools/dbc/dbc_error.h"

namespace flipnet::tools::plant {

SocketTransport::SocketTransport(const std::string& interface, const BusBinding& binding)
    : interface_(interface) {
  std::vector<linux_port::CanRxId> ids;
  bool fd = binding.status.message.fd;
  for (const BusMessage& m : binding.actuators) ids.push_back({m.id, m.extended});
  ids.push_back({binding.status.message.id, binding.status.message.extended});
  for (const BusMessage& m : binding.sensors) fd = fd || m.fd;
  for (const BusMessage& m : binding.actuators) fd = fd || m.fd;
  linux_port::CanSocketConfig config;
  config.interface = interface_.c_str();
  config.rx_ids = {ids.data(), ids.size()};
  config.needs_fd = fd;
  const linux_port::CanPortError error = socket_.open(config);
  if (!error.ok()) {
    char text[256];
    throw ToolError(std::string("--can: ") +
                    linux_port::format_can_port_error(error, text, sizeof text));
  }
}

void SocketTransport::send(const can::CanFrame& frame) {
  const linux_port::CanIoStatus status = socket_.send(frame);
  if (status != linux_port::CanIoStatus::kOk)
    throw ToolError(interface_ + ": sending frame " + dbc_hex(frame.id) +
                    " failed: " + linux_port::can_io_status_name(status));
}

std::optional<can::CanFrame> SocketTransport::receive(int64_t deadline_ns) {
  while (pending_.empty()) {
    linux_port::ReceivedCanFrame rx[32];
    const linux_port::CanReceiveResult got = socket_.receive({rx, 32});
    for (size_t i = 0; i < got.frames; ++i) pending_.push_back(rx[i].frame);
    if (!pending_.empty() || got.bound_reached) break;
    const int64_t left = deadline_ns - now_ns();
    if (left <= 0) return std::nullopt;
    pollfd p{socket_.native_handle(), POLLIN, 0};
    const timespec wait{static_cast<time_t>(left / 1000000000),
                        static_cast<long>(left % 1000000000)};
    if (ppoll(&p, 1, &wait, nullptr) < 0 && errno != EINTR)
      throw ToolError(interface_ + ": poll: " + std::strerror(errno));
  }
  if (pending_.empty()) return std::nullopt;
  const can::CanFrame frame = pending_.front();
  pending_.pop_front();
  return frame;
}

int64_t SocketTransport::now_ns() {
  return linux_port::monotonic_ns();
}

}  // namespace flipnet::tools::plant

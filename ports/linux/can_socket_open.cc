// CanSocket set-up: open, attach (again after the interface was removed) and link checks. The
// only code of the port that may fail for good; the I/O path is can_socket_io.cc.
#include <linux/can/raw.h>
#include <net/if_arp.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "ports/linux/can_socket.h"
#include "ports/linux/monotonic_clock.h"

namespace flipnet::linux_port {

namespace {

CanPortError set_option(int fd, int level, int option, const void* value, socklen_t size,
                        const char* name, const char* what) {
  // cppcheck-suppress [ctunullpointer,nullPointer] ; CAN_RAW_FILTER's "no filter" is NULL, 0
  if (setsockopt(fd, level, option, value, size) == 0) return CanPortError{};
  return make_can_port_error(CanPortErrorCode::kSocketCall, name, errno, what);
}

CanPortError set_int_option(int fd, int level, int option, int value, const char* name,
                            const char* what) {
  return set_option(fd, level, option, &value, sizeof value, name, what);
}

}  // namespace

CanPortError CanSocket::open(const CanSocketConfig& config) {
  const char* name = config.interface;
  if (fd_ >= 0) return make_can_port_error(CanPortErrorCode::kAlreadyOpen, name_, 0, "");
  if (name == nullptr || name[0] == '\0' || strnlen(name, IFNAMSIZ) >= IFNAMSIZ) {
    return make_can_port_error(CanPortErrorCode::kBadInterfaceName, name, 0, "");
  }
  std::memset(name_, 0, sizeof name_);
  std::memcpy(name_, name, strnlen(name, IFNAMSIZ));
  needs_fd_ = config.needs_fd;
  bitrate_switch_ = config.fd_bitrate_switch;
  counters_ = CanSocketCounters{};
  bus_ = CanBusStateTracker{};
  CanPortError error =
      build_can_filters(config.rx_ids, Span<can_filter>(filters_, kMaxCanRxIds), &filter_count_);
  if (!error.ok()) return make_can_port_error(error.code, name_, 0, error.detail, error.value);

  fd_ = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) return make_can_port_error(CanPortErrorCode::kNoCanSupport, name_, errno, "socket");
  const uint32_t error_classes = config.error_classes & CAN_ERR_MASK;
  error = set_option(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &error_classes, sizeof error_classes,
                     name_, "setsockopt(CAN_RAW_ERR_FILTER)");
  if (error.ok()) {
    error = set_int_option(fd_, SOL_SOCKET, SO_TIMESTAMPNS, 1, name_, "setsockopt(SO_TIMESTAMPNS)");
  }
  if (error.ok()) {
    error = set_int_option(fd_, SOL_SOCKET, SO_RXQ_OVFL, 1, name_, "setsockopt(SO_RXQ_OVFL)");
  }
  if (error.ok() && config.receive_buffer_bytes > 0) {
    error = set_int_option(fd_, SOL_SOCKET, SO_RCVBUF, config.receive_buffer_bytes, name_,
                           "setsockopt(SO_RCVBUF)");
  }
  if (error.ok() && config.send_buffer_bytes > 0) {
    error = set_int_option(fd_, SOL_SOCKET, SO_SNDBUF, config.send_buffer_bytes, name_,
                           "setsockopt(SO_SNDBUF)");
  }
  if (error.ok()) error = attach();
  if (!error.ok()) {
    close();
    return error;
  }
  for (size_t i = 0; i < kBatch; ++i) {
    rx_iov_[i] = iovec{&rx_frames_[i], sizeof rx_frames_[i]};
    rx_msgs_[i] = mmsghdr{};
    rx_msgs_[i].msg_hdr.msg_iov = &rx_iov_[i];
    rx_msgs_[i].msg_hdr.msg_iovlen = 1;
    rx_msgs_[i].msg_hdr.msg_control = rx_control_[i];
  }
  return CanPortError{};
}

void CanSocket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

CanPortError CanSocket::attach() {
  ifreq request{};
  std::memcpy(request.ifr_name, name_, sizeof request.ifr_name);
  if (ioctl(fd_, SIOCGIFINDEX, &request) < 0) {
    return make_can_port_error(CanPortErrorCode::kNoSuchInterface, name_, errno, "SIOCGIFINDEX");
  }
  const int index = request.ifr_ifindex;
  if (ioctl(fd_, SIOCGIFHWADDR, &request) < 0) {
    return make_can_port_error(CanPortErrorCode::kSocketCall, name_, errno, "ioctl(SIOCGIFHWADDR)");
  }
  const bool is_can = request.ifr_hwaddr.sa_family == ARPHRD_CAN;
  if (ioctl(fd_, SIOCGIFMTU, &request) < 0) {
    return make_can_port_error(CanPortErrorCode::kSocketCall, name_, errno, "ioctl(SIOCGIFMTU)");
  }
  const auto mtu = static_cast<uint32_t>(request.ifr_mtu);
  // CAN XL interfaces (MTU above 72, kernels 6.2+) carry FD frames too.
  if (!is_can || mtu < CAN_MTU || (mtu > CAN_MTU && mtu < CANFD_MTU)) {
    return make_can_port_error(CanPortErrorCode::kNotCanInterface, name_, 0, "", mtu);
  }
  if (mtu == CAN_MTU && needs_fd_) {
    return make_can_port_error(CanPortErrorCode::kFdOnClassicInterface, name_, 0, "", mtu);
  }
  // The option fails with ENOPROTOOPT on kernels without FD; a classic binding goes on without.
  const int fd_frames = mtu >= CANFD_MTU ? 1 : 0;
  CanPortError error = set_int_option(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, fd_frames, name_,
                                      "setsockopt(CAN_RAW_FD_FRAMES)");
  if (!error.ok() && needs_fd_) return error;
  fd_enabled_ = error.ok() && fd_frames == 1;
  // Filters are set again on every attach: the kernel forgets them when the interface goes.
  error = set_option(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, filter_count_ > 0 ? filters_ : nullptr,
                     static_cast<socklen_t>(filter_count_ * sizeof(can_filter)), name_,
                     "setsockopt(CAN_RAW_FILTER)");
  if (!error.ok()) return error;
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = index;
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) < 0) {
    return make_can_port_error(CanPortErrorCode::kSocketCall, name_, errno, "bind");
  }
  link_ = (ioctl(fd_, SIOCGIFFLAGS, &request) == 0 && (request.ifr_flags & IFF_UP))
              ? CanLinkState::kUp
              : CanLinkState::kDown;
  return CanPortError{};
}

void CanSocket::check_link() {
  // While down or gone every receive and send would probe; once per kLinkProbeNs is enough, and
  // re-attaching takes the kernel's RTNL lock, which `ip link` may be holding.
  const int64_t now = monotonic_ns();
  if (now < next_link_probe_ns_) return;
  next_link_probe_ns_ = now + kLinkProbeNs;
  if (link_ == CanLinkState::kGone) {
    if (attach().ok()) ++counters_.reattachments;  // attach() sets link_ only when it binds
    return;
  }
  ifreq request{};
  std::memcpy(request.ifr_name, name_, sizeof request.ifr_name);
  if (ioctl(fd_, SIOCGIFFLAGS, &request) == 0 && (request.ifr_flags & IFF_UP)) {
    link_ = CanLinkState::kUp;
    ++counters_.link_up_events;
  }
}

void CanSocket::note_link_down() {
  if (link_ == CanLinkState::kUp) ++counters_.link_down_events;
  if (link_ != CanLinkState::kGone) link_ = CanLinkState::kDown;
}

void CanSocket::note_interface_gone() {
  if (link_ != CanLinkState::kGone) ++counters_.interface_lost_events;
  link_ = CanLinkState::kGone;
}

}  // namespace flipnet::linux_port

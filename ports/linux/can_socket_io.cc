// CanSocket's control-path half: a bounded, batched, non-blocking drain and a non-blocking send.
// No heap, no blocking call, and every errno ends as a counted CanIoStatus.
#include <cerrno>
#include <cstring>

#include "ports/linux/can_kernel_frame.h"
#include "ports/linux/can_socket.h"
#include "ports/linux/realtime_to_monotonic.h"

namespace flipnet::linux_port {

namespace {

struct MessageExtras {
  bool has_stamp = false;
  int64_t realtime_ns = 0;
  bool has_drops = false;
  uint32_t drops = 0;
};

MessageExtras read_control(msghdr& header) {
  MessageExtras extras;
  for (cmsghdr* c = CMSG_FIRSTHDR(&header); c != nullptr; c = CMSG_NXTHDR(&header, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SO_TIMESTAMPNS && c->cmsg_len >= CMSG_LEN(sizeof(timespec))) {
      timespec stamp{};
      std::memcpy(&stamp, CMSG_DATA(c), sizeof stamp);
      extras.has_stamp = true;
      extras.realtime_ns = int64_t{stamp.tv_sec} * 1000000000 + stamp.tv_nsec;
    } else if (c->cmsg_type == SO_RXQ_OVFL && c->cmsg_len >= CMSG_LEN(sizeof(uint32_t))) {
      std::memcpy(&extras.drops, CMSG_DATA(c), sizeof extras.drops);
      extras.has_drops = true;
    }
  }
  return extras;
}

}  // namespace

size_t CanSocket::read_batch(Span<ReceivedCanFrame> out, size_t* written, size_t limit,
                             int* error) {
  for (size_t i = 0; i < limit; ++i) {
    rx_msgs_[i].msg_hdr.msg_controllen = kControlBytes;
    rx_msgs_[i].msg_hdr.msg_flags = 0;
    rx_msgs_[i].msg_len = 0;
  }
  const int got = recvmmsg(fd_, rx_msgs_, static_cast<unsigned>(limit), MSG_DONTWAIT, nullptr);
  if (got < 0) {
    *error = errno;
    return 0;
  }
  const int64_t offset = realtime_minus_monotonic_ns();
  for (int i = 0; i < got; ++i) {
    msghdr& header = rx_msgs_[i].msg_hdr;
    const MessageExtras extras = read_control(header);
    // SO_RXQ_OVFL is the socket's running total of drops, sent with frames read after one.
    if (extras.has_drops && extras.drops > counters_.rx_kernel_drops) {
      counters_.rx_kernel_drops = extras.drops;
    }
    if (header.msg_flags & MSG_TRUNC) {
      ++counters_.rx_ignored;
      continue;
    }
    const canfd_frame& raw = rx_frames_[i];
    ReceivedCanFrame& slot = out[*written];
    uint8_t fd_flags = 0;
    switch (from_kernel_frame(raw, rx_msgs_[i].msg_len, &slot.frame, &fd_flags)) {
      case KernelFrameKind::kData:
        slot.fd_flags = fd_flags;
        if (extras.has_stamp) {
          slot.realtime_ns = extras.realtime_ns;
          slot.monotonic_ns = extras.realtime_ns - offset;
        } else {
          ++counters_.rx_missing_timestamps;
          slot.monotonic_ns = clock_ns(CLOCK_MONOTONIC);
          slot.realtime_ns = slot.monotonic_ns + offset;
        }
        ++*written;
        ++counters_.rx_frames;
        break;
      case KernelFrameKind::kError:
        bus_.apply_error_frame(raw.can_id, raw.data, raw.len);
        ++counters_.rx_error_frames;
        break;
      case KernelFrameKind::kRemote:
      case KernelFrameKind::kMalformed:
        ++counters_.rx_ignored;
        break;
    }
  }
  return static_cast<size_t>(got);
}

CanReceiveResult CanSocket::receive(Span<ReceivedCanFrame> out) {
  CanReceiveResult result;
  if (fd_ < 0) {
    result.status = CanIoStatus::kFailed;
    return result;
  }
  if (link_ != CanLinkState::kUp) check_link();
  size_t read = 0;
  int error = 0;
  while (read < out.size && error == 0) {
    const size_t limit = out.size - read < kBatch ? out.size - read : kBatch;
    const size_t got = read_batch(out, &result.frames, limit, &error);
    read += got;
    // cppcheck-suppress knownConditionTrueFalse ; recvmmsg returns fewer when the queue empties
    if (got < limit) break;  // the queue is empty (or the call failed)
  }
  result.bound_reached = out.size > 0 && read == out.size;
  switch (error) {
    case 0:
    case EAGAIN:
    case EINTR:
      break;
    case ENETDOWN:  // reported once per down; the socket stays bound
      note_link_down();
      break;
    case ENODEV:  // the interface was removed: unbound, filters dropped
    case ENXIO:
      note_interface_gone();
      break;
    default:
      ++counters_.unexpected_errors;
      counters_.last_unexpected_errno = error;
      result.status = CanIoStatus::kFailed;
      return result;
  }
  if (link_ == CanLinkState::kDown) result.status = CanIoStatus::kLinkDown;
  if (link_ == CanLinkState::kGone) result.status = CanIoStatus::kInterfaceGone;
  return result;
}

CanIoStatus CanSocket::send(const can::CanFrame& frame) {
  if (fd_ < 0) return CanIoStatus::kFailed;
  if (link_ != CanLinkState::kUp) check_link();
  if (link_ == CanLinkState::kGone) {
    ++counters_.tx_dropped_interface_gone;
    ++counters_.tx_drops_in_a_row;
    return CanIoStatus::kInterfaceGone;
  }
  if (!can::validate_can_frame(frame).ok() || (frame.fd && !fd_enabled_)) {
    ++counters_.tx_refused;
    return CanIoStatus::kRefused;
  }
  canfd_frame raw;  // NOLINT(cppcoreguidelines-pro-type-member-init): to_kernel_frame zeroes it
  const size_t bytes = to_kernel_frame(frame, bitrate_switch_, &raw);
  const ssize_t sent = ::send(fd_, &raw, bytes, MSG_DONTWAIT);
  if (sent == static_cast<ssize_t>(bytes)) {
    ++counters_.tx_frames;
    counters_.tx_drops_in_a_row = 0;
    return CanIoStatus::kOk;
  }
  const int error = sent < 0 ? errno : EMSGSIZE;  // a short write of a frame cannot happen
  ++counters_.tx_drops_in_a_row;
  switch (error) {
    case ENOBUFS:
      ++counters_.tx_dropped_no_buffer;
      return CanIoStatus::kDropped;
    case EAGAIN:
      ++counters_.tx_dropped_would_block;
      return CanIoStatus::kDropped;
    case ENETDOWN:
      ++counters_.tx_dropped_link_down;
      note_link_down();
      return CanIoStatus::kLinkDown;
    case ENODEV:
    case ENXIO:
      ++counters_.tx_dropped_interface_gone;
      note_interface_gone();
      return CanIoStatus::kInterfaceGone;
    default:
      ++counters_.unexpected_errors;
      counters_.last_unexpected_errno = error;
      return CanIoStatus::kFailed;
  }
}

}  // namespace flipnet::linux_port

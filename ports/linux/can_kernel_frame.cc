#include "ports/linux/can_kernel_frame.h"

#include <cstring>

namespace flipnet::linux_port {

size_t to_kernel_frame(const can::CanFrame& frame, bool bitrate_switch, canfd_frame* out) {
  std::memset(out, 0, sizeof *out);
  out->can_id = frame.extended ? (frame.id & CAN_EFF_MASK) | CAN_EFF_FLAG : frame.id & CAN_SFF_MASK;
  out->len = frame.length;
  std::memcpy(out->data, frame.data, frame.length <= CANFD_MAX_DLEN ? frame.length : 0);
  if (!frame.fd) return CAN_MTU;  // the same bytes as struct can_frame: len is can_dlc
  // FDF marks an FD frame for kernels with CAN XL (6.2+); older kernels ignore it.
  out->flags = static_cast<uint8_t>(CANFD_FDF | (bitrate_switch ? CANFD_BRS : 0));
  return CANFD_MTU;
}

KernelFrameKind from_kernel_frame(const canfd_frame& in, size_t read_bytes, can::CanFrame* out,
                                  uint8_t* fd_flags) {
  if (read_bytes != CAN_MTU && read_bytes != CANFD_MTU) return KernelFrameKind::kMalformed;
  if (in.can_id & CAN_ERR_FLAG) return KernelFrameKind::kError;
  if (in.can_id & CAN_RTR_FLAG) return KernelFrameKind::kRemote;
  const bool fd = read_bytes == CANFD_MTU;
  const bool length_ok = fd ? can::is_valid_fd_length(in.len) : in.len <= can::kMaxClassicPayload;
  if (!length_ok) return KernelFrameKind::kMalformed;
  const bool extended = (in.can_id & CAN_EFF_FLAG) != 0;
  out->id = in.can_id & (extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  out->extended = extended ? 1 : 0;
  out->fd = fd ? 1 : 0;
  out->length = in.len;
  out->reserved = 0;
  std::memcpy(out->data, in.data, in.len);
  std::memset(out->data + in.len, 0, sizeof out->data - in.len);
  *fd_flags = fd ? static_cast<uint8_t>(in.flags & (CANFD_BRS | CANFD_ESI)) : 0;
  return KernelFrameKind::kData;
}

}  // namespace flipnet::linux_port

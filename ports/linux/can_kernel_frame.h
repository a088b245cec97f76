// Between the runtime's CanFrame and the kernel's struct can_frame / canfd_frame (the identifier
// with flag bits in can_id; a classic frame is the first 16 bytes, CAN_MTU, an FD frame all 72).
#pragma once

#include <linux/can.h>

#include <cstddef>
#include <cstdint>

#include "runtime/can/can_frame.h"

namespace flipnet::linux_port {

// What a frame read from a CAN_RAW socket is.
enum class KernelFrameKind : uint8_t {
  kData,       // a classic or FD data frame, converted
  kError,      // CAN_ERR_FLAG: for CanBusStateTracker, not the runtime
  kRemote,     // CAN_RTR_FLAG: the runtime has no use for remote requests
  kMalformed,  // a read size other than CAN_MTU / CANFD_MTU, or an invalid length
};

// Fills `out` from a frame that passed validate_can_frame; returns the bytes to write: CAN_MTU
// for classic, CANFD_MTU for FD (flags CANFD_FDF, plus CANFD_BRS when `bitrate_switch`).
size_t to_kernel_frame(const can::CanFrame& frame, bool bitrate_switch, canfd_frame* out);

// Converts `read_bytes` bytes read into `in`. Data frames go to *out and their CANFD_BRS /
// CANFD_ESI bits to *fd_flags (0 for classic); nothing is written for the other kinds.
KernelFrameKind from_kernel_frame(const canfd_frame& in, size_t read_bytes, can::CanFrame* out,
                                  uint8_t* fd_flags);

}  // namespace flipnet::linux_port

// The identifiers a socket receives, turned into the kernel's CAN_RAW_FILTER list. Each filter
// matches exactly one id of one frame format (CAN_EFF_FLAG in the mask, so standard 0x123 and
// extended 0x123 differ) and data frames only (CAN_RTR_FLAG in the mask).
#pragma once

#include <linux/can.h>
#include <linux/can/raw.h>

#include <cstddef>
#include <cstdint>

#include "ports/linux/can_port_error.h"
#include "runtime/span.h"

namespace flipnet::linux_port {

struct CanRxId {
  uint32_t id;    // without flag bits: at most 0x7FF, or 0x1FFFFFFF when extended
  bool extended;  // 29-bit identifier
};

constexpr size_t kMaxCanRxIds = CAN_RAW_FILTER_MAX;  // 512: the kernel refuses more

// Writes one exact-match filter per distinct id into out (duplicates are kept once, first one
// first) and their number into *count. Refuses an id wider than its format or more than out holds
// (at most kMaxCanRxIds). An empty list means a send-only socket. The error names no interface.
CanPortError build_can_filters(Span<const CanRxId> ids, Span<can_filter> out, size_t* count);

}  // namespace flipnet::linux_port

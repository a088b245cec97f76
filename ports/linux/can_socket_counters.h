// Everything a CanSocket counts, for a non-real-time thread to export (compare them with
// `ip -details -statistics link show IFACE`). Plain data, updated in place, never reset.
#pragma once

#include <cstdint>

namespace flipnet::linux_port {

struct CanSocketCounters {
  uint64_t rx_frames = 0;              // data frames handed to the caller
  uint64_t rx_error_frames = 0;        // error frames, decoded into the bus state
  uint64_t rx_ignored = 0;             // remote frames, truncated or malformed reads
  uint64_t rx_missing_timestamps = 0;  // frames without a kernel stamp (stamped at the drain)
  uint32_t rx_kernel_drops = 0;        // SO_RXQ_OVFL: frames the kernel dropped, queue full
  uint64_t tx_frames = 0;
  uint64_t tx_dropped_no_buffer = 0;       // ENOBUFS: device or qdisc queue full (no ACK, bus-off)
  uint64_t tx_dropped_would_block = 0;     // EAGAIN: the socket's send buffer is full
  uint64_t tx_dropped_link_down = 0;       // ENETDOWN
  uint64_t tx_dropped_interface_gone = 0;  // ENXIO / ENODEV
  uint64_t tx_refused = 0;                 // invalid frame, or FD on a classic interface
  uint32_t tx_drops_in_a_row = 0;          // since the last frame sent: a fault after N is the
                                           // loop's call
  uint32_t link_down_events = 0;           // up -> down (ENETDOWN seen)
  uint32_t link_up_events = 0;             // down -> up again
  uint32_t interface_lost_events = 0;      // ENODEV / ENXIO seen
  uint32_t reattachments = 0;              // bound again to an interface of the same name
  uint64_t unexpected_errors = 0;
  int last_unexpected_errno = 0;
};

}  // namespace flipnet::linux_port

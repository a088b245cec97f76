// A CAN_RAW socket bound to one interface by name: the SocketCAN port of the runtime's CAN path.
// open() does every allocation-like step (socket, options, filters, bind); receive() and send()
// then never block, never touch the heap and never stop the loop on a bus or link problem: those
// come back as a CanIoStatus and are counted. See docs/can-bench.md for how it is tested.
#pragma once

#include <linux/can.h>
#include <linux/can/error.h>
#include <net/if.h>
#include <sys/socket.h>
#include <sys/uio.h>

#include <cstddef>
#include <cstdint>

#include "ports/linux/can_bus_state.h"
#include "ports/linux/can_id_filters.h"
#include "ports/linux/can_io_status.h"
#include "ports/linux/can_port_error.h"
#include "ports/linux/can_socket_counters.h"
#include "runtime/can/can_frame.h"
#include "runtime/span.h"

namespace flipnet::linux_port {

// The error classes subscribed by default: every class that changes what the loop should do.
// CAN_ERR_BUSERROR (one frame per bus error) and CAN_ERR_LOSTARB can flood and are left out.
constexpr uint32_t kDefaultCanErrorClasses = CAN_ERR_TX_TIMEOUT | CAN_ERR_CRTL | CAN_ERR_PROT |
                                             CAN_ERR_TRX | CAN_ERR_ACK | CAN_ERR_BUSOFF |
                                             CAN_ERR_RESTARTED | CAN_ERR_CNT;

struct CanSocketConfig {
  const char* interface = nullptr;  // e.g. "can0"; looked up again by name after a removal
  Span<const CanRxId> rx_ids;       // the only ids received; empty = a send-only socket
  bool needs_fd = false;            // refuse a classic (MTU 16) interface
  bool fd_bitrate_switch = true;    // CANFD_BRS on every FD frame sent
  uint32_t error_classes = kDefaultCanErrorClasses;  // CAN_RAW_ERR_FILTER mask, 0 = none
  int receive_buffer_bytes = 0;                      // SO_RCVBUF; 0 keeps the kernel default
  int send_buffer_bytes = 0;                         // SO_SNDBUF; 0 keeps the kernel default
};

// One frame from the kernel, with its receive time. Stamps come from SO_TIMESTAMPNS, taken by the
// kernel when the frame reached the CAN stack, on CLOCK_REALTIME; `monotonic_ns` is that stamp
// moved to CLOCK_MONOTONIC with the clocks' offset read during the drain (realtime_to_monotonic.h).
struct ReceivedCanFrame {
  can::CanFrame frame;
  int64_t monotonic_ns;  // compare this with the loop's clock
  int64_t realtime_ns;   // the kernel's stamp as delivered
  uint8_t fd_flags;      // CANFD_BRS / CANFD_ESI of an FD frame, 0 for classic
};

struct CanReceiveResult {
  size_t frames = 0;  // data frames written to the front of the caller's span
  CanIoStatus status = CanIoStatus::kOk;
  bool bound_reached = false;  // read as many messages as the span holds: more may be queued
};

enum class CanLinkState : uint8_t { kUp, kDown, kGone };

class CanSocket {
 public:
  CanSocket() = default;
  CanSocket(const CanSocket&) = delete;
  CanSocket& operator=(const CanSocket&) = delete;
  ~CanSocket() { close(); }

  // Opens, sets the options and filters, and binds. A down interface opens (kDown); an
  // interface that does not exist, is not CAN, or is classic while `needs_fd` is an error.
  CanPortError open(const CanSocketConfig& config);
  void close();
  bool is_open() const { return fd_ >= 0; }

  // Reads at most out.size messages (data, error and ignored frames all count towards that bound)
  // without blocking; data frames go to out[0, frames), error frames to bus_state().
  CanReceiveResult receive(Span<ReceivedCanFrame> out);
  // Queues one frame without blocking; validates it first.
  CanIoStatus send(const can::CanFrame& frame);

  bool fd_enabled() const { return fd_enabled_; }  // the interface takes FD frames (MTU 72)
  CanLinkState link_state() const { return link_; }
  const CanSocketCounters& counters() const { return counters_; }
  const CanBusStateTracker& bus_state() const { return bus_; }
  const char* interface() const { return name_; }
  int native_handle() const { return fd_; }  // for poll/epoll; never read or write it directly

 private:
  static constexpr size_t kBatch = 16;               // messages per recvmmsg call
  static constexpr size_t kControlBytes = 64;        // room for a timespec and a u32 cmsg
  static constexpr int64_t kLinkProbeNs = 20000000;  // link checks while down: every 20 ms

  CanPortError attach();  // look the name up, check the MTU, set the filters, bind
  void check_link();      // while down or gone: see whether the interface is back
  void note_link_down();
  void note_interface_gone();
  size_t read_batch(Span<ReceivedCanFrame> out, size_t* written, size_t limit, int* error);

  int fd_ = -1;
  char name_[IFNAMSIZ] = {};
  bool needs_fd_ = false;
  bool bitrate_switch_ = true;
  bool fd_enabled_ = false;
  CanLinkState link_ = CanLinkState::kUp;
  int64_t next_link_probe_ns_ = 0;
  can_filter filters_[kMaxCanRxIds] = {};
  size_t filter_count_ = 0;
  CanSocketCounters counters_;
  CanBusStateTracker bus_;
  // Receive buffers, set up by open() so a drain touches no heap.
  canfd_frame rx_frames_[kBatch] = {};
  iovec rx_iov_[kBatch] = {};
  mmsghdr rx_msgs_[kBatch] = {};
  alignas(cmsghdr) uint8_t rx_control_[kBatch][kControlBytes] = {};
};

}  // namespace flipnet::linux_port

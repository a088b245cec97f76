// What one receive or send call on a CanSocket came to. None of these stops a control loop: each
// is counted in CanSocketCounters, and the loop decides (hold, safe command, fault after N).
#pragma once

#include <cstdint>

namespace flipnet::linux_port {

enum class CanIoStatus : uint8_t {
  kOk,
  kDropped,        // send: ENOBUFS (device queue full) or EAGAIN (socket buffer full)
  kLinkDown,       // ENETDOWN: the interface is down; the socket stays bound for when it is up
  kInterfaceGone,  // ENODEV / ENXIO: the interface was removed; re-bound when it is back
  kRefused,        // send: an invalid frame, or an FD frame on a classic interface
  kFailed,         // an errno the port does not expect (counted, errno kept), or not open
};

inline const char* can_io_status_name(CanIoStatus status) {
  switch (status) {
    case CanIoStatus::kOk:
      return "ok";
    case CanIoStatus::kDropped:
      return "dropped";
    case CanIoStatus::kLinkDown:
      return "link down";
    case CanIoStatus::kInterfaceGone:
      return "interface gone";
    case CanIoStatus::kRefused:
      return "refused";
    case CanIoStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

}  // namespace flipnet::linux_port

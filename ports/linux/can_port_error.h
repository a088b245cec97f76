// What went wrong when the SocketCAN port set a socket up: a code, the errno of the failing call
// (0 when the port itself refused), the interface by name and a static detail. Plain data, so
// errors cost no heap and can be kept; format_can_port_error turns one into a line.
#pragma once

#include <net/if.h>

#include <cstddef>
#include <cstdint>

namespace flipnet::linux_port {

enum class CanPortErrorCode : uint8_t {
  kOk = 0,
  kBadInterfaceName,      // empty, or IFNAMSIZ bytes or longer
  kNoCanSupport,          // socket(AF_CAN, SOCK_RAW, CAN_RAW) failed: a kernel without CAN
  kNoSuchInterface,       // SIOCGIFINDEX failed
  kNotCanInterface,       // MTU neither 16 (CAN_MTU) nor 72 (CANFD_MTU)
  kFdOnClassicInterface,  // the binding needs CAN FD, the interface is classic CAN
  kBadFilterId,           // an identifier wider than its 11 or 29 bits
  kTooManyFilters,        // more than CAN_RAW_FILTER_MAX identifiers
  kSocketCall,            // a socket call failed; `detail` names it
  kAlreadyOpen,
};

struct CanPortError {
  CanPortErrorCode code = CanPortErrorCode::kOk;
  int sys_errno = 0;  // errno of the failing call, 0 when the port refused by itself
  char interface[IFNAMSIZ] = {};
  const char* detail = "";  // static text, e.g. "setsockopt(CAN_RAW_FD_FRAMES)"
  uint32_t value = 0;       // the id, count or MTU the message is about
  bool ok() const { return code == CanPortErrorCode::kOk; }
};

// Builds an error naming `interface` (truncated to IFNAMSIZ - 1 bytes).
CanPortError make_can_port_error(CanPortErrorCode code, const char* interface, int sys_errno,
                                 const char* detail, uint32_t value = 0);

// Writes "IFACE: message" into buffer (always NUL-terminated); returns buffer. Uses no heap.
const char* format_can_port_error(const CanPortError& error, char* buffer, size_t buffer_size);

// strerror without its heap path for unknown numbers: "Network is down", or "errno 1234".
const char* errno_text(int sys_errno);

}  // namespace flipnet::linux_port

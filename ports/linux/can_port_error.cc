#include "ports/linux/can_port_error.h"

#include <cstdio>
#include <cstring>

namespace flipnet::linux_port {

CanPortError make_can_port_error(CanPortErrorCode code, const char* interface, int sys_errno,
                                 const char* detail, uint32_t value) {
  CanPortError error;
  error.code = code;
  error.sys_errno = sys_errno;
  error.detail = detail;
  error.value = value;
  if (interface != nullptr) {
    std::snprintf(error.interface, sizeof error.interface, "%s", interface);
  }
  return error;
}

const char* errno_text(int sys_errno) {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 32))
  // Static text; glibc's strerror allocates for numbers it does not know.
  const char* text = strerrordesc_np(sys_errno);
  return text != nullptr ? text : "unknown errno";
#else
  return std::strerror(sys_errno);  // musl and older glibc: static text
#endif
}

const char* format_can_port_error(const CanPortError& error, char* buffer, size_t buffer_size) {
  if (buffer == nullptr || buffer_size == 0) return "";
  const char* name = error.interface[0] != '\0' ? error.interface : "(no interface)";
  const char* why = error.sys_errno != 0 ? errno_text(error.sys_errno) : "";
  switch (error.code) {
    case CanPortErrorCode::kOk:
      std::snprintf(buffer, buffer_size, "%s: ok", name);
      break;
    case CanPortErrorCode::kBadInterfaceName:
      std::snprintf(buffer, buffer_size,
                    "%s: bad interface name (empty, or %u bytes or longer; the limit is IFNAMSIZ)",
                    name, static_cast<unsigned>(IFNAMSIZ));
      break;
    case CanPortErrorCode::kNoCanSupport:
      std::snprintf(buffer, buffer_size,
                    "%s: cannot open a CAN_RAW socket: %s (does this kernel have CAN? see "
                    "docs/can-bench.md)",
                    name, why);
      break;
    case CanPortErrorCode::kNoSuchInterface:
      std::snprintf(buffer, buffer_size, "%s: no such network interface: %s", name, why);
      break;
    case CanPortErrorCode::kNotCanInterface:
      std::snprintf(buffer, buffer_size, "%s: not a CAN interface: MTU %u (CAN has 16, CAN FD 72)",
                    name, error.value);
      break;
    case CanPortErrorCode::kFdOnClassicInterface:
      std::snprintf(buffer, buffer_size,
                    "%s: the binding needs CAN FD but the interface is classic CAN (MTU %u; CAN "
                    "FD needs MTU 72: ip link set %s mtu 72)",
                    name, error.value, name);
      break;
    case CanPortErrorCode::kBadFilterId:
      std::snprintf(buffer, buffer_size, "%s: receive id 0x%X does not fit %s", name, error.value,
                    error.detail);
      break;
    case CanPortErrorCode::kTooManyFilters:
      std::snprintf(buffer, buffer_size, "%s: %u receive ids, the kernel takes at most 512", name,
                    error.value);
      break;
    case CanPortErrorCode::kSocketCall:
      std::snprintf(buffer, buffer_size, "%s: %s failed: %s", name, error.detail, why);
      break;
    case CanPortErrorCode::kAlreadyOpen:
      std::snprintf(buffer, buffer_size, "%s: this CanSocket is already open; close it first",
                    name);
      break;
  }
  return buffer;
}

}  // namespace flipnet::linux_port

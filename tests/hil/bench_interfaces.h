// The interfaces scripts/can-bench.sh brought up: vcan0 (FD, MTU 72) and vcan1 (classic, MTU 16)
// inside UML, unique names natively. The bench exports them; the defaults are UML's names.
#pragma once

#include <cstdlib>

namespace flipnet::linux_port::testing {

inline const char* bench_variable(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && value[0] != '\0' ? value : fallback;
}

inline const char* fd_interface() {
  return bench_variable("CAN_BENCH_FD_IF", "vcan0");
}
inline const char* classic_interface() {
  return bench_variable("CAN_BENCH_CLASSIC_IF", "vcan1");
}

}  // namespace flipnet::linux_port::testing

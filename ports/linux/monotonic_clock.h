// CLOCK_MONOTONIC in nanoseconds: the one clock for step timing (never jumps with wall time).
#pragma once

#include <time.h>

#include <cstdint>

namespace flipnet::linux_port {

inline int64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return int64_t{now.tv_sec} * 1000000000 + now.tv_nsec;
}

}  // namespace flipnet::linux_port

// CLOCK_MONOTONIC in nanoseconds: the one clock for step timing and the control loop (never
// jumps with wall time). clock_gettime on it is a vDSO call: no syscall, no lock.
#pragma once

#include <time.h>

#include <cstdint>

#include "runtime/control/can_transport.h"

namespace flipnet::linux_port {

inline int64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return int64_t{now.tv_sec} * 1000000000 + now.tv_nsec;
}

// NOLINTNEXTLINE(cppcoreguidelines-virtual-class-destructor): final, base dtor protected
class MonotonicClock final : public control::Clock {
 public:
  int64_t now_ns() override { return monotonic_ns(); }
};

}  // namespace flipnet::linux_port

// SocketCAN receive stamps (SO_TIMESTAMPNS) are CLOCK_REALTIME, which NTP or an operator can step;
// the control loop runs on CLOCK_MONOTONIC. The offset between the two, read now, converts one to
// the other; a wall-clock step between a frame's arrival and the conversion shows up as an error
// of that step, which is why the port reads the offset once per drain, right after reading.
#pragma once

#include <time.h>

#include <cstdint>

namespace flipnet::linux_port {

inline int64_t clock_ns(clockid_t clock) {
  timespec now{};
  clock_gettime(clock, &now);
  return int64_t{now.tv_sec} * 1000000000 + now.tv_nsec;
}

// CLOCK_REALTIME minus CLOCK_MONOTONIC, in ns. The realtime read sits between two monotonic
// reads and is paired with their midpoint; of up to three tries the narrowest is kept, so a
// preemption between the reads (or a slow clock_gettime, as in UML) costs less accuracy.
inline int64_t realtime_minus_monotonic_ns() {
  int64_t best_offset = 0;
  int64_t best_span = INT64_MAX;
  for (int attempt = 0; attempt < 3 && best_span > 20000; ++attempt) {
    const int64_t before = clock_ns(CLOCK_MONOTONIC);
    const int64_t realtime = clock_ns(CLOCK_REALTIME);
    const int64_t after = clock_ns(CLOCK_MONOTONIC);
    if (after - before < best_span) {
      best_span = after - before;
      best_offset = realtime - (before + (after - before) / 2);
    }
  }
  return best_offset;
}

}  // namespace flipnet::linux_port

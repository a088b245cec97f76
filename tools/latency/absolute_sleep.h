// Sleeping to a point of an absolute CLOCK_MONOTONIC grid (clock_nanosleep TIMER_ABSTIME), as an
// ECU's periodic task does: the grid does not drift with the time the steps take.
#pragma once

#include <time.h>

#include <cerrno>
#include <cstdint>

namespace flipnet::tools::latency {

inline void sleep_until_ns(int64_t wake_ns) {
  timespec wake{};
  wake.tv_sec = static_cast<time_t>(wake_ns / 1000000000);
  wake.tv_nsec = static_cast<long>(wake_ns % 1000000000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr) == EINTR) {
  }
}

// The next grid point after a step that ended at `now_ns`: `next_ns` itself if still ahead,
// else the first point past now; the points passed over are added to *skipped.
inline int64_t next_grid_point(int64_t next_ns, int64_t period_ns, int64_t now_ns,
                               uint64_t* skipped) {
  if (now_ns < next_ns) return next_ns;
  const int64_t missed = (now_ns - next_ns) / period_ns + 1;
  *skipped += static_cast<uint64_t>(missed);
  return next_ns + missed * period_ns;
}

}  // namespace flipnet::tools::latency

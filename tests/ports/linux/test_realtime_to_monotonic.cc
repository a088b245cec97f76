// The receive stamp conversion: CLOCK_REALTIME minus the clocks' offset lands on CLOCK_MONOTONIC.
#include <time.h>

#include <catch2/catch.hpp>
#include <cstdlib>

#include "ports/linux/realtime_to_monotonic.h"

using flipnet::linux_port::clock_ns;
using flipnet::linux_port::realtime_minus_monotonic_ns;

TEST_CASE("a realtime stamp minus the offset is the monotonic time of the same instant") {
  // Best of 100 tries, so a preemption between the reads on a loaded machine does not count.
  int64_t best = INT64_MAX;
  for (int i = 0; i < 100; ++i) {
    const int64_t offset = realtime_minus_monotonic_ns();
    const int64_t before = clock_ns(CLOCK_MONOTONIC);
    const int64_t realtime = clock_ns(CLOCK_REALTIME);
    const int64_t after = clock_ns(CLOCK_MONOTONIC);
    const int64_t converted = realtime - offset;
    const int64_t error = converted < before  ? before - converted
                          : converted > after ? converted - after
                                              : 0;
    best = error < best ? error : best;
  }
  CHECK(best < 100000);  // 100 us
}

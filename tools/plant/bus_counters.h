// What the lock step counted in one run: how long the ECU took to reach RUN, and how many of the
// run's cycles it answered in another state (their safe actions were applied all the same).
#pragma once

#include <cstdint>

namespace flipnet::tools::plant {

struct RunBusCounts {
  uint64_t warmup_cycles = 0;   // step 0's sensor frames answered before RUN (INIT, WARMUP, ...)
  uint64_t non_run_cycles = 0;  // steps whose answer came with a state other than RUN
  uint64_t wait_statuses = 0;   // RUN statuses seen while silent before the run, until DEGRADED
};

}  // namespace flipnet::tools::plant

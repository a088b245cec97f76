#include "runtime/control/period_schedule.h"

namespace flipnet::control {

void PeriodSchedule::start(int64_t first_wake_ns, int64_t period_ns) {
  start_ns_ = first_wake_ns;
  period_ns_ = period_ns > 0 ? period_ns : 1;
  index_ = 0;
}

uint64_t PeriodSchedule::advance(int64_t now_ns) {
  ++index_;
  const int64_t next = next_wake_ns();
  if (now_ns < next) return 0;
  // now is at or past the next grid point: that one is missed, and every one up to now.
  const uint64_t skipped = static_cast<uint64_t>((now_ns - next) / period_ns_) + 1;
  index_ += skipped;
  return skipped;
}

}  // namespace flipnet::control

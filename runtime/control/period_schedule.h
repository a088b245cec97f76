// The absolute deadline grid of a periodic loop: wake k is at start + k * period, computed from
// the integer cycle index, so nothing drifts. After an overrun the missed grid points are skipped
// and counted, never run back to back (a burst would send stale commands in quick succession).
#pragma once

#include <cstdint>

namespace flipnet::control {

class PeriodSchedule {
 public:
  // The first wake is at first_wake_ns; period_ns > 0.
  void start(int64_t first_wake_ns, int64_t period_ns);

  int64_t next_wake_ns() const { return start_ns_ + static_cast<int64_t>(index_) * period_ns_; }
  uint64_t index() const { return index_; }  // grid points passed, served or skipped
  int64_t period_ns() const { return period_ns_; }

  // The cycle of next_wake_ns() is done and the clock reads now_ns: move to the first grid point
  // after now_ns. Returns how many grid points were skipped (0 when the cycle ended in time).
  uint64_t advance(int64_t now_ns);

 private:
  int64_t start_ns_ = 0;
  int64_t period_ns_ = 1;
  uint64_t index_ = 0;
};

}  // namespace flipnet::control

// A fixed-bin histogram of durations, cyclictest style: kBins bins of one width, an overflow
// count for samples at or beyond the last bin, and exact min, max (with its cycle), mean and
// standard deviation. Recording is O(1) with no heap, so the loop records every cycle; quantiles
// count the overflow in the total, so tail figures are never too low (they read "at least").
#pragma once

#include <cstddef>
#include <cstdint>

namespace flipnet::control {

class LatencyHistogram {
 public:
  static constexpr uint32_t kBins = 10000;

  void init(int64_t bin_width_ns);  // > 0; clears
  void record(int64_t value_ns, uint64_t cycle);

  uint64_t count() const { return count_; }
  uint64_t overflow() const { return overflow_; }
  int64_t bin_width_ns() const { return bin_width_ns_; }
  int64_t limit_ns() const { return bin_width_ns_ * kBins; }
  int64_t min_ns() const { return count_ == 0 ? 0 : min_ns_; }
  int64_t max_ns() const { return count_ == 0 ? 0 : max_ns_; }
  uint64_t max_cycle() const { return max_cycle_; }
  double mean_ns() const;
  double stddev_ns() const;
  uint32_t bin(uint32_t i) const { return bins_[i]; }

  // The upper edge of the bin holding the q-quantile (0 < q <= 1), so the answer is never below
  // the true quantile by more than nothing and above it by at most one bin width. When the
  // quantile falls in the overflow, the exact maximum. 0 when empty.
  int64_t quantile_ns(double q) const;

 private:
  int64_t bin_width_ns_ = 1000;
  uint64_t count_ = 0;
  uint64_t overflow_ = 0;
  int64_t min_ns_ = 0;
  int64_t max_ns_ = 0;
  uint64_t max_cycle_ = 0;
  double sum_ = 0.0;
  double sum_squares_ = 0.0;
  uint32_t bins_[kBins] = {};
};

}  // namespace flipnet::control

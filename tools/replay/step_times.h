// The step times of a replay in constant memory, however many rows the input has: a histogram of
// 1/32-octave bins over every int64 nanosecond count (a bin spans at most 1/32 of its lower
// bound, so a percentile is within 1.6% of the exact one), and the exact maximum.
#pragma once

#include <cstddef>
#include <cstdint>

namespace flipnet::tools {

class StepTimes {
 public:
  void add(int64_t nanoseconds);
  size_t count() const { return count_; }
  // The p-quantile (0..1) in microseconds: the middle of the bin holding the value at rank
  // round(p * (count - 1)) of the sorted times, kept within the exact minimum and maximum.
  double percentile_us(double p) const;
  double max_us() const { return static_cast<double>(max_) / 1000.0; }

 private:
  static constexpr int kSubBinBits = 5;  // 32 bins per octave
  static constexpr int kSubBins = 1 << kSubBinBits;
  // Values below 32 ns have a bin each; then 32 bins for each octave from 2^5 up to 2^62.
  static constexpr int kBins = kSubBins + (62 - kSubBinBits + 1) * kSubBins;

  static int bin_of(uint64_t value);
  static double middle_of(int bin);

  uint64_t bins_[kBins] = {};
  size_t count_ = 0;
  int64_t min_ = 0;
  int64_t max_ = 0;
};

}  // namespace flipnet::tools

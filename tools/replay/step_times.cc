#include "tools/replay/step_times.h"

#include <algorithm>
#include <cmath>

namespace flipnet::tools {

int StepTimes::bin_of(uint64_t value) {
  if (value < static_cast<uint64_t>(kSubBins)) return static_cast<int>(value);
  const int octave = 63 - __builtin_clzll(value);  // >= kSubBinBits
  const int shift = octave - kSubBinBits;
  const int sub = static_cast<int>((value >> shift) & (kSubBins - 1));
  return kSubBins + shift * kSubBins + sub;
}

double StepTimes::middle_of(int bin) {
  if (bin < kSubBins) return static_cast<double>(bin);
  const int shift = (bin - kSubBins) / kSubBins;
  const int sub = (bin - kSubBins) % kSubBins;
  const double lower = std::ldexp(static_cast<double>(kSubBins + sub), shift);
  return lower + (std::ldexp(1.0, shift) - 1.0) / 2.0;
}

void StepTimes::add(int64_t nanoseconds) {
  const int64_t value = std::max<int64_t>(nanoseconds, 0);
  ++bins_[bin_of(static_cast<uint64_t>(value))];
  min_ = count_ == 0 ? value : std::min(min_, value);
  max_ = count_ == 0 ? value : std::max(max_, value);
  ++count_;
}

double StepTimes::percentile_us(double p) const {
  if (count_ == 0) return 0.0;
  const auto rank = static_cast<uint64_t>(p * static_cast<double>(count_ - 1) + 0.5);
  uint64_t seen = 0;
  for (int bin = 0; bin < kBins; ++bin) {
    seen += bins_[bin];
    if (seen > rank) {
      const double ns =
          std::clamp(middle_of(bin), static_cast<double>(min_), static_cast<double>(max_));
      return ns / 1000.0;
    }
  }
  return max_us();
}

}  // namespace flipnet::tools

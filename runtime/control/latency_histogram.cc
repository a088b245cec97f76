#include "runtime/control/latency_histogram.h"

#include <cmath>

namespace flipnet::control {

void LatencyHistogram::init(int64_t bin_width_ns) {
  bin_width_ns_ = bin_width_ns > 0 ? bin_width_ns : 1;
  count_ = 0;
  overflow_ = 0;
  min_ns_ = 0;
  max_ns_ = 0;
  max_cycle_ = 0;
  sum_ = 0.0;
  sum_squares_ = 0.0;
  for (uint32_t& b : bins_) b = 0;
}

void LatencyHistogram::record(int64_t value_ns, uint64_t cycle) {
  // A negative duration (a kernel stamp a hair after the loop's clock read) counts as zero.
  if (value_ns < 0) value_ns = 0;
  if (count_ == 0 || value_ns < min_ns_) min_ns_ = value_ns;
  if (count_ == 0 || value_ns > max_ns_) {
    max_ns_ = value_ns;
    max_cycle_ = cycle;
  }
  ++count_;
  const double v = static_cast<double>(value_ns);
  sum_ += v;
  sum_squares_ += v * v;
  const int64_t index = value_ns / bin_width_ns_;
  if (index >= static_cast<int64_t>(kBins)) {
    ++overflow_;
  } else if (bins_[index] != UINT32_MAX) {
    ++bins_[index];
  }
}

double LatencyHistogram::mean_ns() const {
  return count_ == 0 ? 0.0 : sum_ / static_cast<double>(count_);
}

double LatencyHistogram::stddev_ns() const {
  if (count_ < 2) return 0.0;
  const double n = static_cast<double>(count_);
  const double variance = (sum_squares_ - sum_ * sum_ / n) / (n - 1.0);
  return variance > 0.0 ? std::sqrt(variance) : 0.0;
}

int64_t LatencyHistogram::quantile_ns(double q) const {
  if (count_ == 0) return 0;
  if (q > 1.0) q = 1.0;
  // The rank of the quantile sample, 1-based: ceil(q * n), at least 1.
  uint64_t rank = static_cast<uint64_t>(std::ceil(q * static_cast<double>(count_)));
  if (rank == 0) rank = 1;
  uint64_t seen = 0;
  for (uint32_t i = 0; i < kBins; ++i) {
    seen += bins_[i];
    if (seen >= rank) {
      const int64_t upper = (static_cast<int64_t>(i) + 1) * bin_width_ns_;
      return upper < max_ns_ ? upper : max_ns_;
    }
  }
  return max_ns_;
}

}  // namespace flipnet::control

// The run's step times in fixed-width bins, in cyclictest's shape: one line per bin, "lower edge
// in us, count". Bin i holds the samples in [i * bin_ns, (i + 1) * bin_ns); samples at or past
// the last bin's end count in `overflow` (and are in the exact statistics regardless).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace flipnet::tools::latency {

constexpr size_t kMaxHistogramBins = 10000;

struct Histogram {
  int64_t bin_ns = 1;
  std::vector<uint64_t> counts;  // bin i: [i * bin_ns, (i + 1) * bin_ns)
  uint64_t overflow = 0;
};

// The bin width: p99.9 / 100 rounded up to 1, 2 or 5 x 10^k ns (at least 1 ns), so the bulk of
// a run spans about a hundred bins: 0.1 us bins for a p99.9 of 5 to 10 us. p99.9 is capped at
// 2 x p50 (the jitter target of docs/performance.md): past it the tail is outliers (a shared
// machine), and bins sized by them would put the whole bulk in one or two.
int64_t auto_bin_ns(int64_t p50_ns, int64_t p999_ns);

// Bins from 0 up to the largest sample, at most kMaxHistogramBins of them.
Histogram make_histogram(const std::vector<int64_t>& samples, int64_t bin_ns);

// One "LOWER_US COUNT" line per non-empty bin, lower edges printed to the ns, then
// "# overflow N" (cyclictest prints every bin; the empty ones are left out here).
std::string histogram_text(const Histogram& histogram);

}  // namespace flipnet::tools::latency

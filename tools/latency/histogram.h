// The run's step times in the runtime's own histogram (runtime/control/latency_histogram.h, the
// one flipnet-ecu keeps), printed in cyclictest's shape: one line per bin, "lower edge in us,
// count". Bin i holds the samples in [i * w, (i + 1) * w); samples at or past the last bin's end
// count in the overflow (and are in the exact statistics regardless).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/control/latency_histogram.h"

namespace flipnet::tools::latency {

// The bin width: p99.9 / 100 rounded up to 1, 2 or 5 x 10^k ns (at least 1 ns), so the bulk of
// a run spans about a hundred bins: 0.1 us bins for a p99.9 of 5 to 10 us. p99.9 is capped at
// 2 x p50 (the jitter target of docs/performance.md): past it the tail is outliers (a shared
// machine), and bins sized by them would put the whole bulk in one or two.
int64_t auto_bin_ns(int64_t p50_ns, int64_t p999_ns);

// `samples` in bins of `bin_ns` (cleared first), sample i recorded as cycle i.
void record_samples(const std::vector<int64_t>& samples, int64_t bin_ns,
                    control::LatencyHistogram* histogram);

// The bins from 0 up to the one holding the largest sample (at least 1, at most kBins).
uint32_t bins_in_use(const control::LatencyHistogram& histogram);

// One "LOWER_US COUNT" line per non-empty bin, lower edges printed to the ns, then
// "# overflow N" (cyclictest prints every bin; the empty ones are left out here).
std::string histogram_text(const control::LatencyHistogram& histogram);

}  // namespace flipnet::tools::latency

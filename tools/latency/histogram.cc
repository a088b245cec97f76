#include "tools/latency/histogram.h"

#include <algorithm>
#include <cstdio>

namespace flipnet::tools::latency {

int64_t auto_bin_ns(int64_t p50_ns, int64_t p999_ns) {
  const int64_t anchor = std::min(p999_ns, 2 * p50_ns);
  const double raw = static_cast<double>(anchor) / 100.0;
  for (int64_t magnitude = 1; magnitude <= 1000000000; magnitude *= 10) {
    for (int64_t m : {1, 2, 5}) {
      if (static_cast<double>(m * magnitude) >= raw) return m * magnitude;
    }
  }
  return 1000000000;
}

void record_samples(const std::vector<int64_t>& samples, int64_t bin_ns,
                    control::LatencyHistogram* histogram) {
  histogram->init(bin_ns);
  for (size_t i = 0; i < samples.size(); ++i) histogram->record(samples[i], i);
}

uint32_t bins_in_use(const control::LatencyHistogram& h) {
  const int64_t last = h.max_ns() / h.bin_width_ns();
  return static_cast<uint32_t>(std::min<int64_t>(last + 1, control::LatencyHistogram::kBins));
}

std::string histogram_text(const control::LatencyHistogram& h) {
  std::string text;
  char line[64];
  const uint32_t bins = bins_in_use(h);
  for (uint32_t i = 0; i < bins; ++i) {
    if (h.bin(i) == 0) continue;
    const int64_t lower = static_cast<int64_t>(i) * h.bin_width_ns();
    std::snprintf(line, sizeof line, "%10lld.%03lld %llu\n", static_cast<long long>(lower / 1000),
                  static_cast<long long>(lower % 1000), static_cast<unsigned long long>(h.bin(i)));
    text += line;
  }
  std::snprintf(line, sizeof line, "# overflow %llu\n",
                static_cast<unsigned long long>(h.overflow()));
  return text + line;
}

}  // namespace flipnet::tools::latency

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

Histogram make_histogram(const std::vector<int64_t>& samples, int64_t bin_ns) {
  Histogram h;
  h.bin_ns = std::max<int64_t>(bin_ns, 1);
  int64_t largest = 0;
  for (int64_t v : samples) largest = std::max(largest, v);
  const size_t bins = std::min(static_cast<size_t>(largest / h.bin_ns) + 1, kMaxHistogramBins);
  h.counts.assign(bins, 0);
  for (int64_t v : samples) {
    const int64_t bin = std::max<int64_t>(v, 0) / h.bin_ns;
    if (static_cast<size_t>(bin) < bins) {
      ++h.counts[static_cast<size_t>(bin)];
    } else {
      ++h.overflow;
    }
  }
  return h;
}

std::string histogram_text(const Histogram& h) {
  std::string text;
  char line[64];
  for (size_t i = 0; i < h.counts.size(); ++i) {
    if (h.counts[i] == 0) continue;
    const int64_t lower = static_cast<int64_t>(i) * h.bin_ns;
    std::snprintf(line, sizeof line, "%10lld.%03lld %llu\n", static_cast<long long>(lower / 1000),
                  static_cast<long long>(lower % 1000),
                  static_cast<unsigned long long>(h.counts[i]));
    text += line;
  }
  std::snprintf(line, sizeof line, "# overflow %llu\n",
                static_cast<unsigned long long>(h.overflow));
  return text + line;
}

}  // namespace flipnet::tools::latency

#include "tools/latency/statistics.h"

#include <algorithm>
#include <cmath>

namespace flipnet::tools::latency {

int64_t nearest_rank(const std::vector<int64_t>& sorted, uint64_t numerator, uint64_t denominator) {
  const uint64_t n = sorted.size();
  uint64_t rank = (n * numerator + denominator - 1) / denominator;  // ceil(q * n)
  rank = std::min<uint64_t>(std::max<uint64_t>(rank, 1), n);
  return sorted[static_cast<size_t>(rank - 1)];  // rank <= n = sorted.size()
}

SampleSummary summarize(const std::vector<int64_t>& samples) {
  SampleSummary s;
  s.count = samples.size();
  if (samples.empty()) return s;
  std::vector<int64_t> sorted(samples);
  std::sort(sorted.begin(), sorted.end());
  s.min_ns = sorted.front();
  s.max_ns = sorted.back();
  s.p50_ns = nearest_rank(sorted, 1, 2);
  s.p90_ns = nearest_rank(sorted, 9, 10);
  s.p99_ns = nearest_rank(sorted, 99, 100);
  s.p999_ns = nearest_rank(sorted, 999, 1000);
  s.max_index =
      static_cast<size_t>(std::find(samples.begin(), samples.end(), s.max_ns) - samples.begin());
  // Two passes in long double: the mean first, then the squares about it (no cancellation).
  long double sum = 0;
  for (int64_t v : samples) sum += static_cast<long double>(v);
  const long double mean = sum / static_cast<long double>(samples.size());
  long double squares = 0;
  for (int64_t v : samples) {
    const long double deviation = static_cast<long double>(v) - mean;
    squares += deviation * deviation;
  }
  s.mean_ns = static_cast<double>(mean);
  s.stddev_ns = static_cast<double>(std::sqrt(squares / static_cast<long double>(samples.size())));
  return s;
}

}  // namespace flipnet::tools::latency

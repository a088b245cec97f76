// Exact order statistics of a run's per-step times: the raw nanoseconds are sorted (a copy),
// and a quantile is a sample of the run, never an interpolation or a histogram bin edge.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace flipnet::tools::latency {

struct SampleSummary {
  size_t count = 0;
  int64_t min_ns = 0, p50_ns = 0, p90_ns = 0, p99_ns = 0, p999_ns = 0, max_ns = 0;
  double mean_ns = 0.0;
  double stddev_ns = 0.0;  // population standard deviation (divides by count)
  size_t max_index = 0;    // first sample equal to the max
};

// The nearest-rank quantile q = numerator / denominator of sorted samples: the smallest sample
// with at least q * n samples at or below it, i.e. sorted[ceil(q * n) - 1], in integer
// arithmetic so p99.9 of 1000 samples is the 999th and never rounds to the max. n >= 1.
int64_t nearest_rank(const std::vector<int64_t>& sorted, uint64_t numerator, uint64_t denominator);

// Every figure of the summary; all zero for no samples.
SampleSummary summarize(const std::vector<int64_t>& samples);

}  // namespace flipnet::tools::latency

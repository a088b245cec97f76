// The exact order statistics against values worked out by hand: nearest-rank quantiles (in
// integer arithmetic, so p99.9 of 1000 samples is the 999th, not the max), the population mean
// and standard deviation, the max's index, and misses against a budget.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "tools/latency/latency_report.h"
#include "tools/latency/statistics.h"

namespace latency = flipnet::tools::latency;

TEST_CASE("five samples: quantiles, mean, stddev and the max's index", "[statistics]") {
  const latency::SampleSummary s = latency::summarize({5, 1, 4, 2, 3});
  CHECK(s.count == 5);
  CHECK(s.min_ns == 1);
  CHECK(s.p50_ns == 3);  // ceil(0.5 * 5) = 3rd
  CHECK(s.p90_ns == 5);  // ceil(4.5) = 5th
  CHECK(s.p99_ns == 5);
  CHECK(s.p999_ns == 5);
  CHECK(s.max_ns == 5);
  CHECK(s.max_index == 0);
  CHECK(s.mean_ns == Approx(3.0));
  CHECK(s.stddev_ns == Approx(std::sqrt(2.0)));  // (4 + 1 + 0 + 1 + 4) / 5
}

TEST_CASE("1 to 1000: every quantile is the sample of its rank", "[statistics]") {
  std::vector<int64_t> v;
  for (int64_t i = 1000; i >= 1; --i) v.push_back(i);  // order must not matter
  const latency::SampleSummary s = latency::summarize(v);
  CHECK(s.p50_ns == 500);
  CHECK(s.p90_ns == 900);
  CHECK(s.p99_ns == 990);
  CHECK(s.p999_ns == 999);  // 0.999 * 1000 in floating point would risk rounding up to 1000
  CHECK(s.max_ns == 1000);
  CHECK(s.max_index == 0);
  CHECK(s.mean_ns == Approx(500.5));
  CHECK(s.stddev_ns == Approx(std::sqrt((1000.0 * 1000.0 - 1.0) / 12.0)));
}

TEST_CASE("nearest rank at the edges", "[statistics]") {
  std::vector<int64_t> sorted;
  for (int64_t i = 0; i < 2000; ++i) sorted.push_back(10 * i);
  CHECK(latency::nearest_rank(sorted, 999, 1000) == 10 * 1997);  // the 1998th of 2000
  CHECK(latency::nearest_rank(sorted, 1, 2) == 10 * 999);        // the lower middle
  CHECK(latency::nearest_rank(sorted, 0, 1) == 0);               // rank at least 1
  CHECK(latency::nearest_rank(sorted, 1, 1) == 10 * 1999);
  CHECK(latency::nearest_rank({7}, 999, 1000) == 7);
}

TEST_CASE("one sample and none", "[statistics]") {
  const latency::SampleSummary one = latency::summarize({42});
  CHECK(one.min_ns == 42);
  CHECK(one.p50_ns == 42);
  CHECK(one.p999_ns == 42);
  CHECK(one.max_ns == 42);
  CHECK(one.stddev_ns == 0.0);
  const latency::SampleSummary none = latency::summarize({});
  CHECK(none.count == 0);
  CHECK(none.max_ns == 0);
  CHECK(none.mean_ns == 0.0);
}

TEST_CASE("misses are the samples strictly above the budget", "[statistics]") {
  const std::vector<int64_t> v = {1, 5, 10, 5, 11};
  const latency::Misses m = latency::count_misses(v, 5);
  CHECK(m.count == 2);
  CHECK(m.first_index == 2);
  CHECK(latency::count_misses(v, 11).count == 0);
  CHECK(latency::count_misses(v, 11).first_index == -1);
  CHECK(latency::count_misses(v, 0).count == 0);  // no budget
}

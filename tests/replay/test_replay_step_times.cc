// flipnet-replay's step-time summary (tools/replay/step_times.h) keeps constant memory for any
// row count and stays within a bin's width of the exact percentiles.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "tools/replay/step_times.h"

TEST_CASE("replay step times are within 1.6% of the exact percentiles, the maximum exact",
          "[replay]") {
  flipnet::tools::StepTimes times;
  std::vector<int64_t> exact;
  uint64_t state = 12345;
  for (int i = 0; i < 100000; ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const auto ns = static_cast<int64_t>(200 + (state >> 33) % 2000000);  // 0.2 us to 2 ms
    times.add(ns);
    exact.push_back(ns);
  }
  std::sort(exact.begin(), exact.end());
  for (const double p : {0.0, 0.5, 0.99, 1.0}) {
    CAPTURE(p);
    const auto rank = static_cast<size_t>(p * static_cast<double>(exact.size() - 1) + 0.5);
    const double want = static_cast<double>(exact[rank]) / 1000.0;
    CHECK(times.percentile_us(p) == Approx(want).epsilon(0.016));
  }
  CHECK(times.max_us() == static_cast<double>(exact.back()) / 1000.0);
  CHECK(times.count() == exact.size());
  CHECK(sizeof times < 32 * 1024);
}

TEST_CASE("replay step times of a few steps give those steps' own values", "[replay]") {
  flipnet::tools::StepTimes times;
  for (const int64_t ns : {1410, 1390, 3560}) times.add(ns);
  CHECK(times.percentile_us(0.5) == Approx(1.41).epsilon(0.016));
  CHECK(times.max_us() == 3.56);
  CHECK(times.percentile_us(1.0) == Approx(3.56).epsilon(0.016));
}

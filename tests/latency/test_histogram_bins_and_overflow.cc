// Histogram bins [i * bin, (i + 1) * bin), the overflow past the last bin, the automatic width
// from p99.9 (capped at 2 x p50) and the cyclictest-shaped text.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "tools/latency/histogram.h"

namespace latency = flipnet::tools::latency;

TEST_CASE("samples fall into the bin of their lower edge", "[histogram]") {
  const latency::Histogram h = latency::make_histogram({0, 99, 100, 150, 250}, 100);
  CHECK(h.bin_ns == 100);
  REQUIRE(h.counts.size() == 3);  // up to the largest sample
  CHECK(h.counts[0] == 2);
  CHECK(h.counts[1] == 2);
  CHECK(h.counts[2] == 1);
  CHECK(h.overflow == 0);
}

TEST_CASE("samples past the last bin count as overflow", "[histogram]") {
  const int64_t bin = 100;
  const int64_t end = bin * static_cast<int64_t>(latency::kMaxHistogramBins);
  const latency::Histogram h = latency::make_histogram({5, end - 1, end, end + 5000}, bin);
  REQUIRE(h.counts.size() == latency::kMaxHistogramBins);
  CHECK(h.counts.front() == 1);
  CHECK(h.counts.back() == 1);
  CHECK(h.overflow == 2);
}

TEST_CASE("the automatic bin width", "[histogram]") {
  CHECK(latency::auto_bin_ns(4000, 5000) == 50);   // p99.9 5 us: 50 ns
  CHECK(latency::auto_bin_ns(4000, 7500) == 100);  // p99.9 7.5 us: 0.1 us
  CHECK(latency::auto_bin_ns(60000, 100000) == 1000);
  CHECK(latency::auto_bin_ns(4000, 4000000) == 100);  // outliers: 2 x p50 = 8 us decides
  CHECK(latency::auto_bin_ns(1, 1) == 1);
  CHECK(latency::auto_bin_ns(0, 0) == 1);
}

TEST_CASE("the text has one line per non-empty bin and the overflow", "[histogram]") {
  latency::Histogram h;
  h.bin_ns = 50;
  h.counts = {0, 0, 7, 0, 1234567};
  h.overflow = 3;
  const std::string text = latency::histogram_text(h);
  CHECK(text ==
        "         0.100 7\n"
        "         0.200 1234567\n"
        "# overflow 3\n");
}

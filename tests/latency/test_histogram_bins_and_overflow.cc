// Histogram bins [i * bin, (i + 1) * bin), the overflow past the last bin, the automatic width
// from p99.9 (capped at 2 x p50) and the cyclictest-shaped text.
#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

#include "tools/latency/histogram.h"

namespace latency = flipnet::tools::latency;
using Histogram = flipnet::control::LatencyHistogram;

TEST_CASE("samples fall into the bin of their lower edge", "[histogram]") {
  auto h = std::make_unique<Histogram>();
  latency::record_samples({0, 99, 100, 150, 250}, 100, h.get());
  CHECK(h->bin_width_ns() == 100);
  REQUIRE(latency::bins_in_use(*h) == 3);  // up to the largest sample
  CHECK(h->bin(0) == 2);
  CHECK(h->bin(1) == 2);
  CHECK(h->bin(2) == 1);
  CHECK(h->overflow() == 0);
}

TEST_CASE("samples past the last bin count as overflow", "[histogram]") {
  const int64_t bin = 100;
  const int64_t end = bin * static_cast<int64_t>(Histogram::kBins);
  auto h = std::make_unique<Histogram>();
  latency::record_samples({5, end - 1, end, end + 5000}, bin, h.get());
  REQUIRE(latency::bins_in_use(*h) == Histogram::kBins);
  CHECK(h->bin(0) == 1);
  CHECK(h->bin(Histogram::kBins - 1) == 1);
  CHECK(h->overflow() == 2);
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
  // Bins of 50 ns: 7 samples in bin 2, 1234567 in bin 4, 3 past the last bin.
  std::vector<int64_t> samples(7, 100);
  samples.insert(samples.end(), 1234567, 240);
  samples.insert(samples.end(), 3, 50 * static_cast<int64_t>(Histogram::kBins));
  auto h = std::make_unique<Histogram>();
  latency::record_samples(samples, 50, h.get());
  const std::string text = latency::histogram_text(*h);
  CHECK(text ==
        "         0.100 7\n"
        "         0.200 1234567\n"
        "# overflow 3\n");
}

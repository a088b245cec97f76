// The loop's building blocks: the latency histogram's quantiles, the event ring's order and
// overflow (with two threads), and the safe-action choices.
#include <catch2/catch.hpp>
#include <cmath>
#include <thread>

#include "runtime/control/event_ring.h"
#include "runtime/control/latency_histogram.h"
#include "runtime/control/safe_action.h"

namespace flipnet::control {

TEST_CASE("histogram quantiles are upper bin edges, never below the true quantile", "[histogram]") {
  static LatencyHistogram h;
  h.init(1000);
  for (int v = 1; v <= 1000; ++v) h.record(int64_t{v} * 1000 - 500, static_cast<uint64_t>(v));
  CHECK(h.count() == 1000);
  CHECK(h.quantile_ns(0.5) == 500000);  // the 500th sample, 499.5 us, in the bin [499, 500) us
  CHECK(h.quantile_ns(0.99) == 990000);
  CHECK(h.quantile_ns(0.999) == 999000);
  CHECK(h.quantile_ns(1.0) == 999500);  // capped at the exact maximum
  CHECK(h.max_cycle() == 1000);
  CHECK(h.min_ns() == 500);
  CHECK(h.mean_ns() == Approx(500000.0));
  CHECK(h.stddev_ns() == Approx(288819.0).epsilon(1e-4));  // sqrt((n^2-1)/12) * 1000, n = 1000
}

TEST_CASE("samples beyond the histogram count as overflow, tail quantiles read the max",
          "[histogram]") {
  static LatencyHistogram h;
  h.init(1000);  // 10 ms of 1 us bins
  for (int i = 0; i < 990; ++i) h.record(2000, 0);
  for (int i = 0; i < 10; ++i) h.record(50 * 1000000, 7);
  CHECK(h.overflow() == 10);
  CHECK(h.quantile_ns(0.5) == 3000);
  CHECK(h.quantile_ns(0.999) == 50 * 1000000);
  CHECK(h.max_ns() == 50 * 1000000);
  h.record(-5, 8);  // a kernel stamp a hair after the clock read
  CHECK(h.min_ns() == 0);
}

TEST_CASE("the event ring keeps order, drops and counts when full", "[ring]") {
  EventRing<int, 4> ring;
  for (int i = 0; i < 6; ++i) ring.push(i);
  CHECK(ring.dropped() == 2);
  int v = -1;
  for (int i = 0; i < 4; ++i) {
    REQUIRE(ring.pop(&v));
    CHECK(v == i);
  }
  CHECK_FALSE(ring.pop(&v));
}

TEST_CASE("one producer and one consumer thread see every item in order", "[ring]") {
  static EventRing<uint64_t, 256> ring;
  constexpr uint64_t kItems = 2000000;
  std::thread producer([] {
    for (uint64_t i = 0; i < kItems; ++i) {
      // Yield while full: under valgrind, which runs one thread at a time, a bare spin holds
      // the only running slot until its time slice ends, and the test takes minutes or more.
      while (!ring.push(i)) std::this_thread::yield();
    }
  });
  uint64_t expected = 0;
  bool in_order = true;
  while (expected < kItems) {
    uint64_t v = 0;
    if (ring.pop(&v)) {
      in_order = in_order && v == expected;
      ++expected;
    } else {
      std::this_thread::yield();
    }
  }
  producer.join();
  CHECK(in_order);
}

TEST_CASE("safe action: zero, hold (zero before any policy action) and fixed values", "[safe]") {
  float out[2] = {9.0f, 9.0f};
  const float last[2] = {0.3f, -0.4f};
  SafeAction zero;
  fill_safe_action(zero, {last, 2}, {out, 2});
  CHECK(out[0] == 0.0f);
  CHECK(out[1] == 0.0f);
  SafeAction hold;
  hold.kind = SafeActionKind::kHold;
  fill_safe_action(hold, {last, 2}, {out, 2});
  CHECK(out[0] == 0.3f);
  CHECK(out[1] == -0.4f);
  fill_safe_action(hold, {}, {out, 2});
  CHECK(out[0] == 0.0f);
  SafeAction fixed;
  fixed.kind = SafeActionKind::kFixed;
  fixed.count = 2;
  fixed.values[0] = 0.5f;
  fixed.values[1] = -1.0f;
  fill_safe_action(fixed, {last, 2}, {out, 2});
  CHECK(out[0] == 0.5f);
  CHECK(out[1] == -1.0f);
}

}  // namespace flipnet::control

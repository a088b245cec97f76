// Every fault the loop watches puts out the safe action and DEGRADED, and the loop comes back to
// RUN only after recover_cycles good cycles (and, after an input fault, a refilled window).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "runtime/control/status_frame.h"
#include "tests/control/loop_fixture.h"

namespace flipnet::control::testing {
namespace {

// Runs good cycles (fresh sensors) from *t until the loop is in RUN; returns the cycles taken.
int run_until_run(LoopFixture& fixture, int64_t* t, int limit = 100) {
  for (int k = 1; k <= limit; ++k) {
    *t += 10 * kMs;
    fixture.queue_sensors(0.1, 0.5, *t - kMs);
    fixture.cycle(*t);
    if (fixture.loop->state() == EcuState::kRun) return k;
  }
  return -1;
}

}  // namespace

TEST_CASE("sensor silence: stale after the message timeout, safe action, RUN again after refill",
          "[loop][faults]") {
  LoopFixture fixture;
  LoopConfig config = fixture.default_config();
  config.safe_action.kind = SafeActionKind::kFixed;
  config.safe_action.count = 1;
  config.safe_action.values[0] = 0.25f;
  REQUIRE(fixture.start(config).ok());
  int64_t t = 0;
  REQUIRE(run_until_run(fixture, &t) == 16);
  // The lateral message times out after 3 x 10 ms (GenMsgCycleTime), the heading after 60 ms.
  const int64_t last_frame = t - kMs;
  int64_t degraded_at = 0;
  for (int k = 0; k < 10 && degraded_at == 0; ++k) {
    t += 10 * kMs;
    const auto frames = fixture.cycle(t);
    if (fixture.loop->state() == EcuState::kDegraded) {
      degraded_at = t;
      CHECK(fixture.steer_in(frames) == Approx(0.25).margin(1e-9));
    } else {
      CHECK(fixture.steer_in(frames) != Approx(0.25).margin(1e-9));
    }
  }
  REQUIRE(degraded_at != 0);
  CHECK(degraded_at - last_frame > 30 * kMs);
  CHECK(degraded_at - last_frame <= 30 * kMs + 10 * kMs);  // within the timeout plus one period
  CHECK(fixture.loop->statistics().policy_resets == 1);
  // Back: the window refills (16 cycles), which also covers recover_cycles (5).
  const int back = run_until_run(fixture, &t);
  CHECK(back == 16);
  CHECK(fixture.loop->statistics().cycles ==
        fixture.loop->statistics().policy_cycles + fixture.loop->statistics().safe_cycles);
}

TEST_CASE("a stale limit given at start (flipnet-ecu --stale-ms) replaces the blob's timeouts",
          "[loop][faults]") {
  LoopFixture fixture;
  LoopConfig config = fixture.default_config();
  config.stale_ns = 100 * kMs;
  REQUIRE(fixture.start(config).ok());
  int64_t t = 0;
  REQUIRE(run_until_run(fixture, &t) > 0);
  const int64_t last_frame = t - kMs;
  while (fixture.loop->state() == EcuState::kRun) {
    t += 10 * kMs;
    fixture.cycle(t);
  }
  CHECK(t - last_frame > 100 * kMs);
  CHECK(t - last_frame <= 110 * kMs);
}

TEST_CASE("one stale message among fresh ones is a fault too", "[loop][faults]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());
  int64_t t = 0;
  REQUIRE(run_until_run(fixture, &t) > 0);
  for (int k = 0; k < 10; ++k) {  // the lateral keeps coming, the heading (60 ms timeout) stops
    t += 10 * kMs;
    fixture.queue_lateral(0.1, t - kMs);
    fixture.cycle(t);
  }
  CHECK(fixture.loop->state() == EcuState::kDegraded);
}

TEST_CASE("corrupted E2E frames are ignored and counted, a streak of them is a fault",
          "[loop][faults][e2e]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());
  int64_t t = 0;
  REQUIRE(run_until_run(fixture, &t) > 0);
  // Two corrupted lateral frames in a row (limit 3): ignored, the old value is still fresh.
  for (int k = 0; k < 2; ++k) {
    t += 10 * kMs;
    fixture.queue_lateral(1.5, t - kMs, true);
    fixture.queue_heading(0.5f, t - kMs);
    fixture.cycle(t);
    CHECK(fixture.loop->state() == EcuState::kRun);
    CHECK(fixture.loop->slots().values()[0] == Approx(0.1).margin(0.0005));
  }
  t += 10 * kMs;
  fixture.queue_sensors(0.1, 0.5, t - kMs);  // a good one resets the streak
  fixture.cycle(t);
  CHECK(fixture.loop->state() == EcuState::kRun);
  for (int k = 0; k < 3; ++k) {
    t += 10 * kMs;
    fixture.queue_lateral(0.1, t - kMs, true);
    fixture.queue_heading(0.5f, t - kMs);
    fixture.cycle(t);
  }
  CHECK(fixture.loop->state() == EcuState::kDegraded);
  CHECK(fixture.loop->statistics().e2e_rejections == 5);
  CHECK(fixture.loop->statistics().e2e_fault_cycles == 1);
}

TEST_CASE("an input outside its signal's range, or not finite, is invalid", "[loop][faults]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());
  int64_t t = 0;
  REQUIRE(run_until_run(fixture, &t) > 0);
  t += 10 * kMs;
  fixture.queue_sensors(2.5, 0.5, t - kMs);  // [-2, 2] m in the DBC; the 16 raw bits hold 16 m
  fixture.cycle(t);
  CHECK(fixture.loop->state() == EcuState::kDegraded);
  CHECK(fixture.loop->statistics().invalid_input_cycles == 1);
  REQUIRE(run_until_run(fixture, &t) > 0);
  t += 10 * kMs;
  fixture.queue_lateral(0.1, t - kMs);
  fixture.queue_heading(std::numeric_limits<float>::quiet_NaN(), t - kMs);
  const auto frames = fixture.cycle(t);
  CHECK(fixture.loop->state() == EcuState::kDegraded);
  CHECK(fixture.steer_in(frames) == 0.0);
  CHECK(fixture.loop->statistics().invalid_input_cycles == 2);
}

TEST_CASE("bus-off and a link down are faults, RUN after recover_cycles good cycles",
          "[loop][faults]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());
  int64_t t = 0;
  REQUIRE(run_until_run(fixture, &t) > 0);
  fixture.bus.health_.bus_state = 3;
  t += 10 * kMs;
  fixture.queue_sensors(0.1, 0.5, t - kMs);
  fixture.cycle(t);
  CHECK(fixture.loop->state() == EcuState::kDegraded);
  fixture.bus.health_.bus_state = 0;
  // The window was kept (no input fault): recover_cycles = 5 good cycles.
  CHECK(run_until_run(fixture, &t) == 5);
  fixture.bus.health_.link_up = false;
  t += 10 * kMs;
  fixture.queue_sensors(0.1, 0.5, t - kMs);
  fixture.cycle(t);
  CHECK(fixture.loop->state() == EcuState::kDegraded);
  fixture.bus.health_.link_up = true;
  CHECK(run_until_run(fixture, &t) == 5);
  CHECK(fixture.loop->statistics().bus_off_cycles == 1);
  CHECK(fixture.loop->statistics().link_down_cycles == 1);
  CHECK(fixture.loop->statistics().policy_resets == 0);
}

TEST_CASE("hold repeats the last policy action, zero before there is one", "[loop][safe]") {
  LoopFixture fixture;
  LoopConfig config = fixture.default_config();
  config.safe_action.kind = SafeActionKind::kHold;
  REQUIRE(fixture.start(config).ok());
  int64_t t = 10 * kMs;
  fixture.queue_sensors(0.3, 1.0, t - kMs);
  CHECK(fixture.steer_in(fixture.cycle(t)) == 0.0);  // WARMUP, nothing to hold yet
  REQUIRE(run_until_run(fixture, &t) > 0);
  t += 10 * kMs;
  fixture.queue_sensors(0.3, 1.0, t - kMs);
  const double last = fixture.steer_in(fixture.cycle(t));
  REQUIRE(last != 0.0);
  fixture.bus.health_.bus_state = 3;
  t += 10 * kMs;
  fixture.queue_sensors(-0.3, -1.0, t - kMs);
  CHECK(fixture.steer_in(fixture.cycle(t)) == last);
}

TEST_CASE("shutdown sends the status (STOPPED), then the safe action, last", "[loop][safe]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());
  int64_t t = 0;
  REQUIRE(run_until_run(fixture, &t) > 0);
  const size_t before = fixture.bus.sent.size();
  fixture.loop->send_final_safe_action();
  REQUIRE(fixture.bus.sent.size() == before + 2);
  CHECK(fixture.bus.sent[before].id == 0x700);
  StatusReport status;
  REQUIRE(read_status_frame(fixture.bus.sent[before], &status));
  CHECK(status.state == EcuState::kStopped);
  CHECK(fixture.steer_of(fixture.bus.sent.back()) == 0.0);
}

TEST_CASE("a zero or hold safe action is refused when zero lies outside an action's range",
          "[loop][safe]") {
  LoopFixture fixture;
  // The steering range made [0.5, 1] in place: zero would be clamped into a 0.5 command.
  for (uint32_t i = 0; i < fixture.binding.signal_count; ++i) {
    if (!fixture.binding.is_receive(fixture.binding.signals[i].message_index))
      const_cast<blob::SignalRecord&>(fixture.binding.signals[i]).layout.minimum = 0.5;
  }
  LoopConfig c = fixture.default_config();
  CHECK(fixture.start(c).code == ErrorCode::kBadArgument);
  c.safe_action.kind = SafeActionKind::kHold;
  CHECK(fixture.start(c).code == ErrorCode::kBadArgument);
  c.safe_action.kind = SafeActionKind::kFixed;
  c.safe_action.count = 1;
  c.safe_action.values[0] = 0.75f;
  CHECK(fixture.start(c).ok());
}

TEST_CASE("time in each state adds up to the run, INIT counted from the driver's start",
          "[loop][states]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());
  fixture.loop->begin(0);
  int64_t t = 25 * kMs;  // the first cycle comes a while after start
  for (int k = 0; k < 40; ++k, t += 10 * kMs) {
    if (k > 2) fixture.queue_sensors(0.1, 0.5, t - kMs);
    fixture.cycle(t);
  }
  fixture.loop->finish(t);
  const LoopStatistics& s = fixture.loop->statistics();
  int64_t total = 0;
  for (int64_t part : s.time_in_state_ns) total += part;
  CHECK(total == t);
  CHECK(s.time_in_state_ns[static_cast<int>(EcuState::kInit)] == 25 * kMs + 3 * 10 * kMs);
  CHECK(s.stale_cycles == 0);  // INIT's missing inputs are not staleness
}

TEST_CASE("dropped sends are counted and do not stop the loop", "[loop][faults]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());
  fixture.bus.drop_sends = true;
  int64_t t = 0;
  for (int k = 0; k < 5; ++k) {
    t += 10 * kMs;
    fixture.queue_sensors(0.1, 0.5, t - kMs);
    fixture.cycle(t);
  }
  CHECK(fixture.loop->statistics().frames_dropped == 10);
  CHECK(fixture.loop->statistics().frames_sent == 0);
  CHECK(fixture.loop->statistics().cycles == 5);
}

}  // namespace flipnet::control::testing

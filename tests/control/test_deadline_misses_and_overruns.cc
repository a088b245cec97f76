// The deadline: an action not ready in time is replaced by the safe action and counted; a single
// miss keeps RUN, miss_limit in a row degrade. Overruns skip grid points and never burst.
#include <catch2/catch.hpp>

#include "runtime/control/period_schedule.h"
#include "tests/control/loop_fixture.h"

namespace flipnet::control::testing {

TEST_CASE("an action ready after the deadline goes out as the safe action, and is counted",
          "[loop][deadline]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());  // deadline 5 ms
  int64_t t = 0;
  for (int k = 0; k < 20; ++k) {
    t += 10 * kMs;
    fixture.queue_sensors(0.4, 1.0, t - kMs);
    fixture.cycle(t);
  }
  REQUIRE(fixture.loop->state() == EcuState::kRun);
  fixture.clock.step = 6 * kMs;  // every clock read 6 ms after the last: compute takes 6 ms
  t += 10 * kMs;
  fixture.queue_sensors(0.4, 1.0, t - kMs);
  auto frames = fixture.cycle(t);
  CHECK(fixture.steer_in(frames) == 0.0);
  CHECK(fixture.loop->state() == EcuState::kRun);  // one miss is not a fault
  CHECK(fixture.loop->statistics().deadline_misses == 1);
  CHECK(fixture.loop->statistics().compute_time.max_ns() == 6 * kMs);
  fixture.clock.step = 0;
  t += 10 * kMs;
  fixture.queue_sensors(0.4, 1.0, t - kMs);
  frames = fixture.cycle(t);
  CHECK(fixture.steer_in(frames) != 0.0);  // on time again: the policy's action
  LoopEvent event;
  bool saw_miss = false;
  while (fixture.events.pop(&event)) saw_miss |= event.kind == LoopEventKind::kDeadlineMiss;
  CHECK(saw_miss);
}

TEST_CASE("miss_limit deadline misses in a row make the loop DEGRADED", "[loop][deadline]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());  // miss_limit 3, recover_cycles 5
  int64_t t = 0;
  for (int k = 0; k < 20; ++k) {
    t += 10 * kMs;
    fixture.queue_sensors(0.4, 1.0, t - kMs);
    fixture.cycle(t);
  }
  fixture.clock.step = 6 * kMs;
  for (int k = 0; k < 3; ++k) {
    t += 10 * kMs;
    fixture.queue_sensors(0.4, 1.0, t - kMs);
    fixture.cycle(t);
    CHECK(fixture.loop->state() == (k < 2 ? EcuState::kRun : EcuState::kDegraded));
  }
  fixture.clock.step = 0;
  int cycles = 0;
  while (fixture.loop->state() != EcuState::kRun && cycles < 50) {
    t += 10 * kMs;
    fixture.queue_sensors(0.4, 1.0, t - kMs);
    fixture.cycle(t);
    ++cycles;
  }
  CHECK(cycles == 5);
  CHECK(fixture.loop->statistics().deadline_misses == 3);
  CHECK(fixture.loop->statistics().policy_resets == 0);  // timing faults keep the window
}

TEST_CASE("the deadline counts from the cycle's start, so a late wake-up eats into it",
          "[loop][deadline]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());
  int64_t t = 0;
  for (int k = 0; k < 20; ++k) {
    t += 10 * kMs;
    fixture.queue_sensors(0.4, 1.0, t - kMs);
    fixture.cycle(t);
  }
  t += 10 * kMs;
  fixture.queue_sensors(0.4, 1.0, t - kMs);
  fixture.clock.time = t + 6 * kMs;  // woke 6 ms after the grid point; compute itself is instant
  fixture.loop->drain();
  fixture.loop->run_cycle(t, t + 6 * kMs);
  CHECK(fixture.loop->statistics().deadline_misses == 1);
  CHECK(fixture.loop->statistics().wake_latency.max_ns() == 6 * kMs);
}

TEST_CASE("the grid is absolute: wake k is start + k * period, with no drift", "[schedule]") {
  PeriodSchedule schedule;
  schedule.start(1000, 10000000);
  uint64_t skipped = 0;
  for (int k = 0; k < 1000000; ++k) skipped += schedule.advance(schedule.next_wake_ns() - 1);
  CHECK(skipped == 0);
  CHECK(schedule.next_wake_ns() == 1000 + 1000000LL * 10000000LL);
}

TEST_CASE("an overrun skips the missed grid points and counts them, never bursting", "[schedule]") {
  PeriodSchedule schedule;
  schedule.start(0, 10);
  CHECK(schedule.advance(5) == 0);  // done at 5, next wake 10
  CHECK(schedule.next_wake_ns() == 10);
  CHECK(schedule.advance(20) == 1);  // the cycle at 10 done exactly at 20: 20 is missed
  CHECK(schedule.next_wake_ns() == 30);
  CHECK(schedule.advance(75) == 4);  // 40, 50, 60, 70 missed; next 80
  CHECK(schedule.next_wake_ns() == 80);
  CHECK(schedule.index() == 8);
}

TEST_CASE("skipped periods are counted in the loop's statistics", "[loop][deadline]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());
  fixture.loop->note_skipped_periods(0, 0);
  fixture.loop->note_skipped_periods(3, 100 * kMs);
  CHECK(fixture.loop->statistics().skipped_periods == 3);
  LoopEvent event;
  REQUIRE(fixture.events.pop(&event));
  CHECK(event.kind == LoopEventKind::kSkippedPeriods);
  CHECK(event.value == 3);
}

}  // namespace flipnet::control::testing

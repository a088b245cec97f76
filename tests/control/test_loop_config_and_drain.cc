// What init refuses, and what one drain does: bounded reads, the trigger, frames of other ids.
#include <catch2/catch.hpp>

#include "tests/control/loop_bench.h"

namespace flipnet::control::testing {

TEST_CASE("init refuses a configuration the model or binding cannot honour", "[loop][config]") {
  LoopBench bench;
  LoopConfig c = bench.default_config();
  SECTION("a fixed safe value outside its signal's range") {
    c.safe_action.kind = SafeActionKind::kFixed;
    c.safe_action.count = 1;
    c.safe_action.values[0] = 1.5f;  // SteerRequest is [-1, 1]
    CHECK(bench.start(c).code == ErrorCode::kBadArgument);
  }
  SECTION("the wrong number of fixed safe values") {
    c.safe_action.kind = SafeActionKind::kFixed;
    c.safe_action.count = 2;
    CHECK(bench.start(c).code == ErrorCode::kBadArgument);
  }
  SECTION("a status id already bound to a message") {
    c.status_id = 0x100;
    CHECK(bench.start(c).code == ErrorCode::kIoDuplicateMessage);
  }
  SECTION("a status id wider than 11 bits on a standard frame") {
    c.status_id = 0x800;
    CHECK(bench.start(c).code == ErrorCode::kBadCanId);
  }
  SECTION("a trigger that is a sent message") {
    c.trigger_message = bench.steer_message;
    CHECK(bench.start(c).code == ErrorCode::kBadArgument);
  }
  SECTION("no deadline") {
    c.deadline_ns = 0;
    CHECK(bench.start(c).code == ErrorCode::kBadArgument);
  }
}

TEST_CASE("a drain reads at most max_drain_frames; the rest waits for the next cycle",
          "[loop][drain]") {
  LoopBench bench;
  LoopConfig c = bench.default_config();
  c.max_drain_frames = 20;
  REQUIRE(bench.start(c).ok());
  for (int i = 0; i < 30; ++i) bench.queue_heading(static_cast<float>(i), kMs);
  CHECK(bench.loop->drain().frames == 20);
  CHECK(bench.loop->statistics().drain_bound_hits == 1);
  CHECK(bench.loop->slots().values()[1] == 19.0f);
  CHECK(bench.loop->drain().frames == 10);
  CHECK(bench.loop->slots().values()[1] == 29.0f);  // the newest value wins
}

TEST_CASE("the trigger is the arrival of its message only; other ids are counted, not used",
          "[loop][drain]") {
  LoopBench bench;
  LoopConfig c = bench.default_config();
  c.trigger_message = bench.lateral_message;
  REQUIRE(bench.start(c).ok());
  bench.queue_heading(1.0f, 3 * kMs);
  CHECK_FALSE(bench.loop->drain().triggered);
  ReceivedFrame other{};
  other.frame.id = 0x555;
  other.frame.length = 8;
  bench.bus.inbox.push_back(other);
  bench.queue_lateral(0.2, 4 * kMs);
  bench.queue_lateral(0.3, 5 * kMs);
  const DrainResult d = bench.loop->drain();
  CHECK(d.triggered);
  CHECK(d.trigger_ns == 4 * kMs);  // the first trigger frame's arrival
  CHECK(bench.loop->statistics().frames_not_bound == 1);
  bench.queue_lateral(0.2, 6 * kMs, true);  // a rejected frame is no trigger
  CHECK_FALSE(bench.loop->drain().triggered);
}

TEST_CASE("a frame of a bound id with the wrong length is refused and counted", "[loop][drain]") {
  LoopBench bench;
  REQUIRE(bench.start().ok());
  ReceivedFrame short_frame{};
  short_frame.frame.id = 0x101;
  short_frame.frame.length = 2;
  bench.bus.inbox.push_back(short_frame);
  bench.loop->drain();
  CHECK(bench.loop->statistics().frames_wrong_format == 1);
  CHECK_FALSE(bench.loop->slots().ever_received(1));
}

}  // namespace flipnet::control::testing

namespace flipnet::control::testing {

TEST_CASE("a trigger timeout cycle sends the safe action and keeps state and window",
          "[loop][drain]") {
  LoopBench bench;
  LoopConfig c = bench.default_config();
  c.trigger_message = bench.lateral_message;
  REQUIRE(bench.start(c).ok());
  int64_t t = 0;
  for (int k = 0; k < 20; ++k) {
    t += 10 * kMs;
    bench.queue_sensors(0.1, 0.5, t - kMs);
    bench.cycle(t);
  }
  REQUIRE(bench.loop->state() == EcuState::kRun);
  REQUIRE(bench.opened.policy().steps_since_reset() == 20);
  // One trigger missing (a corrupted frame, a late sensor): this cycle only.
  bench.loop->note_timeout_cycle();
  auto frames = bench.cycle(t + 10 * kMs);
  CHECK(bench.loop->state() == EcuState::kRun);
  CHECK(bench.steer_in(frames) == 0.0);
  CHECK(bench.opened.policy().steps_since_reset() == 20);  // the held value was not stepped on
  CHECK(bench.loop->statistics().timeout_cycles == 1);
  CHECK(bench.loop->statistics().stale_cycles == 0);
  t += 20 * kMs;
  bench.queue_sensors(0.1, 0.5, t - kMs);
  frames = bench.cycle(t);
  CHECK(bench.steer_in(frames) != 0.0);  // the next trigger: the policy again
  // Silence: timeout cycles until the lateral message's own timeout (30 ms) makes it stale.
  const int64_t last = t - kMs;
  while (bench.loop->state() == EcuState::kRun && t < last + kMs * 200) {
    t += 10 * kMs;
    bench.loop->note_timeout_cycle();
    bench.cycle(t);
  }
  CHECK(bench.loop->state() == EcuState::kDegraded);
  CHECK(t - last > 30 * kMs);
  CHECK(t - last <= 40 * kMs);
}

TEST_CASE("a batch of error frames does not end the drain before the data behind it",
          "[loop][drain]") {
  LoopBench bench;
  REQUIRE(bench.start().ok());
  bench.bus.error_batches = 2;
  bench.queue_heading(7.0f, kMs);
  CHECK(bench.loop->drain().frames == 1);
  CHECK(bench.loop->slots().values()[1] == 7.0f);
}

}  // namespace flipnet::control::testing

// What init refuses, and what one drain does: bounded reads, the trigger, frames of other ids.
#include <catch2/catch.hpp>

#include "tests/control/loop_fixture.h"

namespace flipnet::control::testing {

TEST_CASE("init refuses a configuration the model or binding cannot honour", "[loop][config]") {
  LoopFixture fixture;
  LoopConfig c = fixture.default_config();
  SECTION("a fixed safe value outside its signal's range") {
    c.safe_action.kind = SafeActionKind::kFixed;
    c.safe_action.count = 1;
    c.safe_action.values[0] = 1.5f;  // SteerRequest is [-1, 1]
    CHECK(fixture.start(c).code == ErrorCode::kBadArgument);
  }
  SECTION("the wrong number of fixed safe values") {
    c.safe_action.kind = SafeActionKind::kFixed;
    c.safe_action.count = 2;
    CHECK(fixture.start(c).code == ErrorCode::kBadArgument);
  }
  SECTION("a status id already bound to a message") {
    c.status_id = 0x100;
    CHECK(fixture.start(c).code == ErrorCode::kIoDuplicateMessage);
  }
  SECTION("a status id wider than 11 bits on a standard frame") {
    c.status_id = 0x800;
    CHECK(fixture.start(c).code == ErrorCode::kBadCanId);
  }
  SECTION("a trigger that is a sent message") {
    c.trigger_message = fixture.steer_message;
    CHECK(fixture.start(c).code == ErrorCode::kBadArgument);
  }
  SECTION("no deadline") {
    c.deadline_ns = 0;
    CHECK(fixture.start(c).code == ErrorCode::kBadArgument);
  }
}

TEST_CASE("a drain reads at most max_drain_frames, the rest waits for the next cycle",
          "[loop][drain]") {
  LoopFixture fixture;
  LoopConfig c = fixture.default_config();
  c.max_drain_frames = 20;
  REQUIRE(fixture.start(c).ok());
  for (int i = 0; i < 30; ++i) fixture.queue_heading(static_cast<float>(i), kMs);
  CHECK(fixture.loop->drain().frames == 20);
  CHECK(fixture.loop->statistics().drain_bound_hits == 1);
  CHECK(fixture.loop->slots().values()[1] == 19.0f);
  CHECK(fixture.loop->drain().frames == 10);
  CHECK(fixture.loop->slots().values()[1] == 29.0f);  // the newest value wins
}

TEST_CASE("the trigger is the arrival of its message only, other ids are counted, not used",
          "[loop][drain]") {
  LoopFixture fixture;
  LoopConfig c = fixture.default_config();
  c.trigger_message = fixture.lateral_message;
  REQUIRE(fixture.start(c).ok());
  fixture.queue_heading(1.0f, 3 * kMs);
  CHECK_FALSE(fixture.loop->drain().triggered);
  ReceivedFrame other{};
  other.frame.id = 0x555;
  other.frame.length = 8;
  fixture.bus.inbox.push_back(other);
  fixture.queue_lateral(0.2, 4 * kMs);
  fixture.queue_lateral(0.3, 5 * kMs);
  const DrainResult d = fixture.loop->drain();
  CHECK(d.triggered);
  CHECK(d.trigger_ns == 4 * kMs);  // the first trigger frame's arrival
  CHECK(fixture.loop->statistics().frames_not_bound == 1);
  fixture.queue_lateral(0.2, 6 * kMs, true);  // a rejected frame is no trigger
  CHECK_FALSE(fixture.loop->drain().triggered);
}

TEST_CASE("a frame of a bound id with the wrong length is refused and counted", "[loop][drain]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());
  ReceivedFrame short_frame{};
  short_frame.frame.id = 0x101;
  short_frame.frame.length = 2;
  fixture.bus.inbox.push_back(short_frame);
  fixture.loop->drain();
  CHECK(fixture.loop->statistics().frames_wrong_format == 1);
  CHECK_FALSE(fixture.loop->slots().ever_received(1));
}

}  // namespace flipnet::control::testing

namespace flipnet::control::testing {

TEST_CASE("a trigger timeout cycle sends the safe action and keeps state and window",
          "[loop][drain]") {
  LoopFixture fixture;
  LoopConfig c = fixture.default_config();
  c.trigger_message = fixture.lateral_message;
  REQUIRE(fixture.start(c).ok());
  int64_t t = 0;
  for (int k = 0; k < 20; ++k) {
    t += 10 * kMs;
    fixture.queue_sensors(0.1, 0.5, t - kMs);
    fixture.cycle(t);
  }
  REQUIRE(fixture.loop->state() == EcuState::kRun);
  REQUIRE(fixture.opened.policy().steps_since_reset() == 20);
  // One trigger missing (a corrupted frame, a late sensor): this cycle only.
  fixture.loop->note_timeout_cycle();
  auto frames = fixture.cycle(t + 10 * kMs);
  CHECK(fixture.loop->state() == EcuState::kRun);
  CHECK(fixture.steer_in(frames) == 0.0);
  CHECK(fixture.opened.policy().steps_since_reset() == 20);  // the held value was not stepped on
  CHECK(fixture.loop->statistics().timeout_cycles == 1);
  CHECK(fixture.loop->statistics().stale_cycles == 0);
  t += 20 * kMs;
  fixture.queue_sensors(0.1, 0.5, t - kMs);
  frames = fixture.cycle(t);
  CHECK(fixture.steer_in(frames) != 0.0);  // the next trigger: the policy again
  // Silence: timeout cycles until the lateral message's own timeout (30 ms) makes it stale.
  const int64_t last = t - kMs;
  while (fixture.loop->state() == EcuState::kRun && t < last + kMs * 200) {
    t += 10 * kMs;
    fixture.loop->note_timeout_cycle();
    fixture.cycle(t);
  }
  CHECK(fixture.loop->state() == EcuState::kDegraded);
  CHECK(t - last > 30 * kMs);
  CHECK(t - last <= 40 * kMs);
}

TEST_CASE("a batch of error frames does not end the drain before the data behind it",
          "[loop][drain]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());
  fixture.bus.error_batches = 2;
  fixture.queue_heading(7.0f, kMs);
  CHECK(fixture.loop->drain().frames == 1);
  CHECK(fixture.loop->slots().values()[1] == 7.0f);
}

}  // namespace flipnet::control::testing

// INIT until every input has arrived, WARMUP (safe action) while the window fills, then RUN with
// the policy's own action: the same, step for step, as a second policy fed the same (quantized)
// observations.
#include <catch2/catch.hpp>
#include <cmath>

#include "runtime/control/status_frame.h"
#include "tests/control/loop_fixture.h"

namespace flipnet::control::testing {

TEST_CASE("the loop stays in INIT until every input arrived, sending the safe action",
          "[loop][states]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());
  int64_t t = 10 * kMs;
  auto frames = fixture.cycle(t);
  CHECK(fixture.loop->state() == EcuState::kInit);
  REQUIRE(frames.size() == 2);  // the action, then the status
  CHECK(fixture.steer_in(frames) == 0.0);
  StatusReport status;
  REQUIRE(read_status_frame(frames.back(), &status));
  CHECK(frames.back().id == 0x700);
  CHECK(status.state == EcuState::kInit);
  // Only one of the two messages: still INIT.
  fixture.queue_lateral(0.1, t + kMs);
  fixture.cycle(t + 10 * kMs);
  CHECK(fixture.loop->state() == EcuState::kInit);
  fixture.queue_heading(1.0f, t + 11 * kMs);
  fixture.cycle(t + 20 * kMs);
  CHECK(fixture.loop->state() == EcuState::kWarmup);
}

TEST_CASE("WARMUP lasts until the window holds obs_len observations, then RUN follows the policy",
          "[loop][states]") {
  LoopFixture fixture;
  ReferencePolicy reference(fixture);
  REQUIRE(fixture.start().ok());
  const uint32_t obs_len = fixture.opened.model().obs_len;
  REQUIRE(obs_len == 16);
  int64_t t = 0;
  for (uint32_t k = 0; k < obs_len + 40; ++k) {
    t += 10 * kMs;
    const double lateral = 0.5 * std::sin(0.1 * k);
    const double heading = 2.0 * std::cos(0.07 * k);
    fixture.queue_sensors(lateral, heading, t - kMs);
    const auto frames = fixture.cycle(t);
    const float expected =
        reference.step(static_cast<float>(quantized(lateral, 0.0005)), static_cast<float>(heading));
    INFO("cycle " << k);
    if (k + 1 < obs_len) {
      CHECK(fixture.loop->state() == EcuState::kWarmup);
      CHECK(fixture.steer_in(frames) == 0.0);
    } else {
      CHECK(fixture.loop->state() == EcuState::kRun);
      CHECK(fixture.steer_in(frames) == Approx(quantized(expected, 0.0001)).margin(1e-9));
    }
  }
  const LoopStatistics& s = fixture.loop->statistics();
  CHECK(s.cycles == obs_len + 40);
  CHECK(s.policy_cycles == 41);
  CHECK(s.safe_cycles == obs_len - 1);
  CHECK(s.cycles == s.policy_cycles + s.safe_cycles);
  CHECK(s.transition_count == 2);  // INIT -> WARMUP -> RUN
  CHECK(s.transitions[1].to == EcuState::kRun);
  CHECK(s.transitions[1].cycle == obs_len - 1);
}

TEST_CASE("a model without a window (MLP) runs from the first complete observation",
          "[loop][states]") {
  LoopFixture fixture(FixtureModel::kMlp);
  ReferencePolicy reference(fixture);
  REQUIRE(fixture.opened.model().obs_len == 1);
  REQUIRE(fixture.start().ok());
  fixture.queue_sensors(0.2, -1.0, 9 * kMs);
  const auto frames = fixture.cycle(10 * kMs);
  CHECK(fixture.loop->state() == EcuState::kRun);
  const float expected = reference.step(0.2f, -1.0f);
  CHECK(fixture.steer_in(frames) == Approx(quantized(expected, 0.0001)).margin(1e-9));
}

TEST_CASE("the status frame carries state, alive counter and counters every cycle",
          "[loop][status]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());
  int64_t t = 0;
  for (int k = 0; k < 300; ++k) {
    t += 10 * kMs;
    if (k < 250) fixture.queue_sensors(0.1, 0.2, t - kMs);
    const auto frames = fixture.cycle(t);
    StatusReport status;
    REQUIRE(read_status_frame(frames.back(), &status));
    INFO("cycle " << k);
    CHECK(status.alive == static_cast<uint8_t>(k));  // wraps at 256
    CHECK(status.state == fixture.loop->state());
    CHECK(status.stale_cycles == fixture.loop->statistics().stale_cycles);
  }
  CHECK(fixture.loop->state() == EcuState::kDegraded);
  CHECK(fixture.loop->statistics().stale_cycles > 0);
}

}  // namespace flipnet::control::testing

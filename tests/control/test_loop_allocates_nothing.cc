// The real-time rule, checked: after init, cycles of every kind (warm-up, run, faults, misses,
// recovery, status, shutdown) make no heap call.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "tests/control/loop_fixture.h"
#include "tests/support/allocation_counter.h"

namespace flipnet::control::testing {

TEST_CASE("20000 cycles through every state and fault allocate nothing", "[loop][realtime]") {
  LoopFixture fixture;
  REQUIRE(fixture.start().ok());
  int64_t t = 0;
  size_t allocations = 0;
  for (int k = 0; k < 20000; ++k) {
    t += 10 * kMs;
    const int phase = k % 1000;
    if (phase < 700 || phase >= 760) {  // 60 cycles of silence every 1000: stale, then refill
      const bool corrupt = phase % 97 == 0 || (phase >= 600 && phase < 604);  // a streak too
      const double lateral = phase == 300 ? 2.5 : 0.1 * (phase % 7);          // 2.5: out of range
      fixture.queue_lateral(lateral, t - kMs, corrupt);
      fixture.queue_heading(phase == 400 ? std::nanf("") : 0.5f, t - kMs);
    }
    fixture.bus.health_.bus_state = phase >= 850 && phase < 860 ? 3 : 0;
    fixture.bus.health_.link_up = !(phase >= 500 && phase < 505);
    fixture.bus.drop_sends = phase >= 520 && phase < 523;
    fixture.bus.error_batches = phase == 530 ? 2 : 0;
    fixture.clock.step = phase >= 900 && phase < 904 ? 6 * kMs : 0;
    fixture.clock.time = t;
    flipnet::testing::AllocationCounter counter;
    fixture.loop->drain();
    if (phase == 200) fixture.loop->note_timeout_cycle();
    fixture.loop->run_cycle(t, t);
    if (phase == 950) fixture.loop->note_skipped_periods(2, t);
    allocations += counter.stop();
  }
  {
    flipnet::testing::AllocationCounter counter;
    fixture.loop->send_final_safe_action();
    fixture.loop->finish(t);
    allocations += counter.stop();
  }
  CHECK(allocations == 0);
  const LoopStatistics& s = fixture.loop->statistics();
  CHECK(s.cycles == 20000);
  CHECK(s.cycles == s.policy_cycles + s.safe_cycles);
  CHECK(s.stale_cycles > 0);
  CHECK(s.invalid_input_cycles >= 40);
  CHECK(s.e2e_fault_cycles > 0);
  CHECK(s.link_down_cycles == 100);
  CHECK(s.frames_dropped > 0);
  CHECK(s.timeout_cycles == 20);
  CHECK(s.skipped_periods == 40);
  CHECK(s.bus_off_cycles == 200);
  CHECK(s.deadline_misses == 80);
  CHECK(s.e2e_rejections > 0);
  CHECK(s.cycles_in_state[static_cast<int>(EcuState::kRun)] > 10000);
}

TEST_CASE("the allocation counter does see an allocation", "[loop][realtime]") {
  flipnet::testing::AllocationCounter counter;
  std::vector<int> values(100, 3);  // a new/delete pair the compiler may not elide
  const size_t counted = counter.stop();
  CHECK(values[99] == 3);
  CHECK(counted > 0);
}

}  // namespace flipnet::control::testing

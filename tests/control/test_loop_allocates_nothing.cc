// The real-time rule, checked: after init, cycles of every kind (warm-up, run, faults, misses,
// recovery, status, shutdown) make no heap call.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "tests/control/loop_bench.h"
#include "tests/support/allocation_counter.h"

namespace flipnet::control::testing {

TEST_CASE("20000 cycles through every state and fault allocate nothing", "[loop][realtime]") {
  LoopBench bench;
  REQUIRE(bench.start().ok());
  int64_t t = 0;
  size_t allocations = 0;
  for (int k = 0; k < 20000; ++k) {
    t += 10 * kMs;
    const int phase = k % 1000;
    if (phase < 700 || phase >= 760) {  // 60 cycles of silence every 1000: stale, then refill
      const bool corrupt = phase % 97 == 0 || (phase >= 600 && phase < 604);  // a streak too
      const double lateral = phase == 300 ? 2.5 : 0.1 * (phase % 7);          // 2.5: out of range
      bench.queue_lateral(lateral, t - kMs, corrupt);
      bench.queue_heading(phase == 400 ? std::nanf("") : 0.5f, t - kMs);
    }
    bench.bus.health_.bus_state = phase >= 850 && phase < 860 ? 3 : 0;
    bench.bus.health_.link_up = !(phase >= 500 && phase < 505);
    bench.bus.drop_sends = phase >= 520 && phase < 523;
    bench.bus.error_batches = phase == 530 ? 2 : 0;
    bench.clock.step = phase >= 900 && phase < 904 ? 6 * kMs : 0;
    bench.clock.time = t;
    flipnet::testing::AllocationCounter counter;
    bench.loop->drain();
    if (phase == 200) bench.loop->note_timeout_cycle();
    bench.loop->run_cycle(t, t);
    if (phase == 950) bench.loop->note_skipped_periods(2, t);
    allocations += counter.stop();
  }
  {
    flipnet::testing::AllocationCounter counter;
    bench.loop->send_final_safe_action();
    bench.loop->finish(t);
    allocations += counter.stop();
  }
  CHECK(allocations == 0);
  const LoopStatistics& s = bench.loop->statistics();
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

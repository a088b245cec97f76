// Rules 3 and 4 of docs/realtime-rules.md, on one long run of flipnet-ecu's loop: after init no
// heap call (any thread: the loop, the driver, the transport, the reporter), and after warm-up no
// page fault in the loop thread, with memory locked as flipnet-ecu locks it.
// FLIPNET_RT_PERIODS sets the run's length (default 100000 periods of 100 us).
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>

#include "tests/realtime/ecu_loop_run.h"

namespace flipnet::tools::ecu::testing {

TEST_CASE("flipnet-ecu's loop makes no heap call after init and takes no page fault after warm-up",
          "[realtime][ecu_loop]") {
  EcuLoopRunConfig config;
  if (const char* periods = std::getenv("FLIPNET_RT_PERIODS")) {
    config.periods = std::strtoull(periods, nullptr, 10);
  }
  const EcuLoopRun run = run_ecu_loop(config);
  const control::LoopStatistics& s = run.statistics;
  std::printf(
      "ecu loop: %llu periods of %lld us in %.2f s: %llu cycles (%llu policy, %llu safe, %llu "
      "deadline misses, %llu skipped periods); heap calls after init: %llu allocations, %llu "
      "frees (%s); page faults after warm-up: %ld; memory locked: %s\n",
      static_cast<unsigned long long>(config.periods), static_cast<long long>(config.period_us),
      run.wall_s, static_cast<unsigned long long>(s.cycles),
      static_cast<unsigned long long>(s.policy_cycles),
      static_cast<unsigned long long>(s.safe_cycles),
      static_cast<unsigned long long>(s.deadline_misses),
      static_cast<unsigned long long>(s.skipped_periods),
      static_cast<unsigned long long>(run.heap_allocations),
      static_cast<unsigned long long>(run.heap_frees), run.heap_method,
      run.page_faults_after_warmup, run.memory_locked ? "yes" : "no");
  REQUIRE(run.driver_error == 0);
  // Every grid point is a cycle or a counted skip. How many cycles miss the 50 us deadline and
  // send the safe action depends on the machine's load: only demand that the policy ran.
  CHECK(s.cycles + s.skipped_periods + 1 >= config.periods);
  CHECK(s.cycles >= config.periods / 10);
  CHECK(s.policy_cycles > 0);
  CHECK(s.cycles_in_state[static_cast<int>(control::EcuState::kRun)] > 0);

  CHECK(run.heap_allocations == 0);
  CHECK(run.heap_frees == 0);
  CHECK(run.memory_locked);
  CHECK(run.page_faults_after_warmup == 0);
}

}  // namespace flipnet::tools::ecu::testing

// The long run's two figures can be non-zero: a heap call and a fresh page touched inside one
// drain of flipnet-ecu's loop, after warm-up, show up as heap calls and a page fault.
#include <sys/mman.h>

#include <catch2/catch.hpp>
#include <cstdlib>

#include "tests/realtime/ecu_loop_run.h"

namespace flipnet::tools::ecu::testing {
namespace {

struct Violation {
  volatile unsigned char* page = nullptr;
};

void violate_once(uint64_t receive_call, void* context) {
  if (receive_call != 500) return;                    // well after the fault mark at cycle 100
  void* (*volatile allocator)(size_t) = std::malloc;  // not paired away by the compiler
  void* p = allocator(64);
  static_cast<volatile unsigned char*>(p)[0] = 1;
  std::free(p);
  static_cast<Violation*>(context)->page[0] = 1;
}

// After mlockall: a page of its own, unlocked and dropped, so the first touch faults.
void arm(SensorFeed& feed, void* context) {
  const size_t page = 4096;
  void* mapping = mmap(nullptr, page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  REQUIRE(mapping != MAP_FAILED);
  munlock(mapping, page);
  REQUIRE(madvise(mapping, page, MADV_DONTNEED) == 0);
  static_cast<Violation*>(context)->page = static_cast<volatile unsigned char*>(mapping);
  feed.hook = violate_once;
  feed.hook_context = context;
}

}  // namespace

TEST_CASE("a heap call and a fresh page inside flipnet-ecu's loop are counted",
          "[realtime][ecu_loop]") {
  Violation violation;
  EcuLoopRunConfig config;
  config.periods = 5000;
  config.prepare = arm;
  config.prepare_context = &violation;
  const EcuLoopRun run = run_ecu_loop(config);
  REQUIRE(run.statistics.cycles > 500);
  CHECK(run.heap_allocations >= 1);
  CHECK(run.heap_frees >= 1);
  CHECK(run.page_faults_after_warmup >= 1);
}

}  // namespace flipnet::tools::ecu::testing

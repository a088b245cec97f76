// The measured loop's own counters can see what they must report as zero: a hook inside the
// timed region of each step that touches a fresh page, or allocates, shows up as page faults and
// heap calls; the same loop without the hook shows none. Also the port's heap counter on its own.
#include <catch2/catch.hpp>

#include <sys/mman.h>

#include <cstdlib>
#include <cstring>

#include "ports/linux/heap_call_counter.h"
#include "ports/linux/loaded_policy.h"
#include "ports/linux/monotonic_clock.h"
#include "tools/latency/input_rows.h"
#include "tools/latency/resource_usage.h"
#include "tools/latency/step_measurement.h"

namespace latency = flipnet::tools::latency;
namespace lp = flipnet::linux_port;

namespace {

const char* const kModel = FLIPNET_SOURCE_DIR "/models/lane-keeping/flipnet.flip";
constexpr size_t kPage = 4096;

struct FreshPages {
  unsigned char* base = nullptr;
};

void touch_page(size_t step, void* context) {
  static_cast<FreshPages*>(context)->base[step * kPage] = 1;
}

void allocate(size_t step, void*) {
  // Through a volatile pointer, so the compiler cannot pair and remove the calls.
  void* (*volatile allocator)(size_t) = std::malloc;
  void* p = allocator(64 + step);
  static_cast<volatile unsigned char*>(p)[0] = 1;
  std::free(p);
}

latency::MeasuredRun run_steps(lp::LoadedPolicy& loaded, size_t steps, void (*hook)(size_t, void*),
                               void* context) {
  const latency::InputRows rows = latency::random_input_rows(loaded.model(), 256, 7);
  latency::MeasureConfig config;
  config.warmup = 100;
  config.steps = steps;
  config.inside_step = hook;
  config.hook_context = context;
  latency::MeasuredRun run(steps, false, loaded.model().action_dim);
  latency::measure_steps(loaded.policy(), rows, config, &run);
  REQUIRE_FALSE(run.failed);
  return run;
}

}  // namespace

TEST_CASE("fresh pages touched inside the measured steps are counted as page faults",
          "[counters]") {
  lp::LoadedPolicy loaded;
  char error[256];
  REQUIRE(loaded.load(kModel, true, error, sizeof error));
  const size_t steps = 64;
  void* mapping =
      mmap(nullptr, steps * kPage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  REQUIRE(mapping != MAP_FAILED);
  madvise(mapping, steps * kPage, MADV_NOHUGEPAGE);  // one fault per 4 KiB page, not per 2 MiB
  FreshPages pages{static_cast<unsigned char*>(mapping)};

  // A first run pays for what runs for the first time: under qemu-user the translation of the
  // measured code faults in qemu's code buffer, in this thread (seen once in 216 target tests).
  run_steps(loaded, steps, nullptr, nullptr);
  const latency::MeasuredRun quiet = run_steps(loaded, steps, nullptr, nullptr);
  CHECK(quiet.faults.total() == 0);
  const latency::MeasuredRun touched = run_steps(loaded, steps, touch_page, &pages);
  CHECK(touched.faults.minor >= static_cast<int64_t>(steps));
  munmap(mapping, steps * kPage);
}

TEST_CASE("allocations inside the measured steps are counted as heap calls", "[counters]") {
  lp::LoadedPolicy loaded;
  char error[256];
  REQUIRE(loaded.load(kModel, true, error, sizeof error));
  const latency::MeasuredRun quiet = run_steps(loaded, 500, nullptr, nullptr);
  CHECK(quiet.heap.total() == 0);
  const latency::MeasuredRun allocating = run_steps(loaded, 500, allocate, nullptr);
  CHECK(allocating.heap.allocations >= 500);
  CHECK(allocating.heap.frees >= 500);
}

TEST_CASE("the heap counter counts calls only when it is on", "[counters]") {
  // Called through volatile pointers: compilers may drop an allocation whose pointer goes
  // nowhere (clang does, new/delete and realloc/free pairs included).
  void* (*volatile allocator)(size_t) = std::malloc;
  void* (*volatile reallocator)(void*, size_t) = std::realloc;
  void (*volatile deallocator)(void*) = std::free;
  void* (*volatile array_new)(size_t) = ::operator new[];
  void (*volatile array_delete)(void*) = ::operator delete[];
  lp::start_counting_heap_calls();
  void* p = allocator(100);
  void* q = reallocator(p, 200);
  deallocator(q);
  void* text = array_new(10);
  array_delete(text);
  const lp::HeapCallCount counted = lp::stop_counting_heap_calls();
  CHECK(counted.allocations >= 3);  // malloc, realloc, new[]
  CHECK(counted.frees >= 2);        // free, delete[]
  void* after = allocator(100);
  deallocator(after);
  const lp::HeapCallCount later = lp::heap_calls_so_far();
  CHECK(later.allocations == counted.allocations);
  CHECK(later.frees == counted.frees);
  CHECK(std::strlen(lp::heap_call_counter_method()) > 0);
}

TEST_CASE("a period puts the steps on a grid and measures the wake latency", "[counters]") {
  lp::LoadedPolicy loaded;
  char error[256];
  REQUIRE(loaded.load(kModel, true, error, sizeof error));
  const latency::InputRows rows = latency::random_input_rows(loaded.model(), 16, 3);
  latency::MeasureConfig config;
  config.warmup = 5;
  config.steps = 50;
  config.period_ns = 1000000;  // 1 ms: 55 ms in all
  latency::MeasuredRun run(config.steps, true, loaded.model().action_dim);
  const int64_t start = lp::monotonic_ns();
  latency::measure_steps(loaded.policy(), rows, config, &run);
  const int64_t elapsed = lp::monotonic_ns() - start;
  REQUIRE_FALSE(run.failed);
  CHECK(elapsed >= 54000000);  // 55 grid points 1 ms apart, the first 1 ms after the start
  REQUIRE(run.wake_ns.size() == 50);
  for (int64_t wake : run.wake_ns) CHECK(wake >= 0);  // never before the grid point
  for (int64_t step : run.step_ns) CHECK(step > 0);
}

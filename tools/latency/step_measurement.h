// The timed loop: warm-up steps, then the measured steps, each Policy::step bracketed by two
// CLOCK_MONOTONIC reads and its nanoseconds stored in an array sized before the run. Around the
// measured steps it counts page faults (getrusage) and heap calls (the port's counter); the
// printing of progress is left out of both.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ports/linux/heap_call_counter.h"
#include "runtime/policy.h"
#include "runtime/status.h"
#include "tools/latency/cache_evictor.h"
#include "tools/latency/input_rows.h"
#include "tools/latency/progress.h"
#include "tools/latency/resource_usage.h"

namespace flipnet::tools::latency {

struct MeasureConfig {
  size_t warmup = 0;
  size_t steps = 1;
  int64_t period_ns = 0;            // 0: back to back; else an absolute grid with wake latency
  CacheEvictor* evictor = nullptr;  // --cold-cache: evict before every step, outside the timing
  Progress* progress = nullptr;
  // Tests only: runs inside the timed region of every measured step, after Policy::step, so a
  // test can prove that faults and heap calls made there are seen.
  void (*inside_step)(size_t step, void* context) = nullptr;
  void* hook_context = nullptr;
};

struct MeasuredRun {
  // Sized (and touched) by the constructor, before the run and before mlockall.
  MeasuredRun(size_t steps, bool periodic, uint32_t action_dim);

  std::vector<int64_t> step_ns;  // one per measured step
  std::vector<int64_t> wake_ns;  // with a period: wake-up minus grid point, one per step
  std::vector<float> action;
  uint64_t skipped_periods = 0;  // grid points passed over by late steps
  FaultCount faults;             // during the measured steps
  linux_port::HeapCallCount heap;
  ResourceSample after;           // at the end of the run
  int64_t clock_overhead_ns = 0;  // the cheapest of 1000 back-to-back clock reads (not removed)
  bool failed = false;            // a step returned an error: the run stopped there
  size_t failed_step = 0;         // counted from the first warm-up step
  Status failure;
};

// Runs config.warmup + config.steps steps of `policy` on `rows` (cycled) into `run`.
void measure_steps(Policy& policy, const InputRows& rows, const MeasureConfig& config,
                   MeasuredRun* run);

// The cheapest of `tries` pairs of back-to-back monotonic clock reads, in ns.
int64_t clock_read_overhead_ns(int tries = 1000);

}  // namespace flipnet::tools::latency

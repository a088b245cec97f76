#include "tools/latency/step_measurement.h"

#include <algorithm>
#include <climits>

#include "ports/linux/monotonic_clock.h"
#include "tools/latency/absolute_sleep.h"

namespace flipnet::tools::latency {

namespace lp = linux_port;

MeasuredRun::MeasuredRun(size_t steps, bool periodic, uint32_t action_dim)
    : step_ns(steps, 0), wake_ns(periodic ? steps : 0, 0), action(action_dim, 0.0f) {}

int64_t clock_read_overhead_ns(int tries) {
  int64_t best = INT64_MAX;
  for (int i = 0; i < tries; ++i) {
    const int64_t a = lp::monotonic_ns();
    const int64_t b = lp::monotonic_ns();
    best = std::min(best, b - a);
  }
  return best;
}

void measure_steps(Policy& policy, const InputRows& rows, const MeasureConfig& config,
                   MeasuredRun* run) {
  run->clock_overhead_ns = clock_read_overhead_ns();
  const size_t total = config.warmup + config.steps;
  const Span<float> action{run->action.data(), run->action.size()};
  // Progress is looked at every 4096 steps, or about every 250 ms on a slow grid.
  size_t stride = 4096;
  if (config.period_ns > 0)
    stride = static_cast<size_t>(std::max<int64_t>(1, 250000000 / config.period_ns));
  const bool show = config.progress != nullptr && config.progress->enabled();
  ExcludedCost excluded;
  ResourceSample before;
  uint64_t warmup_skips = 0;
  int64_t next_wake = lp::monotonic_ns() + config.period_ns;
  for (size_t i = 0; i < total; ++i) {
    const bool measured = i >= config.warmup;
    const size_t k = i - config.warmup;  // meaningful when measured
    if (i == config.warmup) {
      before = sample_resources();
      lp::start_counting_heap_calls();
    }
    if (measured && show && k % stride == 0) report_progress(*config.progress, k, &excluded);
    if (rows.starts_episode(i)) policy.reset();  // outside the timed region below
    if (config.evictor != nullptr) config.evictor->evict();
    if (config.period_ns > 0) {
      sleep_until_ns(next_wake);
      const int64_t woke = lp::monotonic_ns();
      if (measured) run->wake_ns[k] = woke - next_wake;
    }
    const float* observation = rows.row(i);
    // The timed region: two clock reads around the step and nothing else (the hook is null
    // outside tests).
    const int64_t start = lp::monotonic_ns();
    const Status status = policy.step({observation, rows.width}, action);
    if (config.inside_step != nullptr && measured) config.inside_step(k, config.hook_context);
    const int64_t stop = lp::monotonic_ns();
    if (measured) run->step_ns[k] = stop - start;
    if (!status.ok()) {
      run->failed = true;
      run->failed_step = i;
      run->failure = status;
      break;
    }
    if (config.period_ns > 0)
      next_wake =
          next_grid_point(next_wake + config.period_ns, config.period_ns, lp::monotonic_ns(),
                          measured ? &run->skipped_periods : &warmup_skips);
  }
  run->heap = lp::stop_counting_heap_calls();
  run->after = sample_resources();
  run->faults = faults_between(before, run->after);
  excluded.remove_from(&run->faults, &run->heap);
  if (config.progress != nullptr) config.progress->finish();
}

}  // namespace flipnet::tools::latency

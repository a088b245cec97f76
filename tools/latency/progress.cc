#include "tools/latency/progress.h"

#include <unistd.h>

#include <cstdio>

#include "ports/linux/monotonic_clock.h"

namespace flipnet::tools::latency {

Progress::Progress(bool enabled, const char* what, size_t total)
    : enabled_(enabled && isatty(STDERR_FILENO) == 1), what_(what), total_(total) {}

void Progress::update(size_t done) {
  if (!enabled_) return;
  const int64_t now = linux_port::monotonic_ns();
  if (printed_ && now - last_print_ns_ < 250000000) return;
  last_print_ns_ = now;
  printed_ = true;
  std::fprintf(stderr, "\rflipnet-latency: %zu of %zu %s (%.0f %%)   ", done, total_, what_,
               100.0 * static_cast<double>(done) / static_cast<double>(total_));
}

void Progress::finish() {
  if (enabled_ && printed_) std::fprintf(stderr, "\r%60s\r", "");
}

void ExcludedCost::remove_from(FaultCount* faults_seen,
                               linux_port::HeapCallCount* heap_seen) const {
  faults_seen->minor -= faults.minor;
  faults_seen->major -= faults.major;
  heap_seen->allocations -= heap.allocations;
  heap_seen->frees -= heap.frees;
}

void report_progress(Progress& progress, size_t done, ExcludedCost* excluded) {
  const ResourceSample before = sample_resources();
  const linux_port::HeapCallCount heap_before = linux_port::heap_calls_so_far();
  progress.update(done);
  const linux_port::HeapCallCount heap_after = linux_port::heap_calls_so_far();
  const FaultCount faults = faults_between(before, sample_resources());
  excluded->faults.minor += faults.minor;
  excluded->faults.major += faults.major;
  excluded->heap.allocations += heap_after.allocations - heap_before.allocations;
  excluded->heap.frees += heap_after.frees - heap_before.frees;
}

}  // namespace flipnet::tools::latency

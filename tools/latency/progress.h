// Progress of a long run on a terminal: a line on stderr rewritten in place, only when stderr is
// a terminal, at most four times a second. The measuring loop asks only every few thousand
// steps and leaves the time and faults the printing costs out of its figures.
#pragma once

#include <cstddef>
#include <cstdint>

#include "ports/linux/heap_call_counter.h"
#include "tools/latency/resource_usage.h"

namespace flipnet::tools::latency {

class Progress {
 public:
  // `enabled` false (or stderr not a terminal) makes every call a no-op.
  Progress(bool enabled, const char* what, size_t total);
  bool enabled() const { return enabled_; }
  // Prints "done of total" if the last print is 250 ms old or more.
  void update(size_t done);
  // Clears the line.
  void finish();

 private:
  bool enabled_ = false;
  const char* what_;
  size_t total_;
  int64_t last_print_ns_ = 0;
  bool printed_ = false;
};

// What progress printing cost in page faults and heap calls inside a measured run, to be taken
// out of the run's figures.
struct ExcludedCost {
  FaultCount faults;
  linux_port::HeapCallCount heap;

  void remove_from(FaultCount* faults_seen, linux_port::HeapCallCount* heap_seen) const;
};

// progress.update(done), its faults and heap calls added to *excluded.
void report_progress(Progress& progress, size_t done, ExcludedCost* excluded);

}  // namespace flipnet::tools::latency

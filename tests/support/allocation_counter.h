// Counts calls into the heap (malloc, calloc, realloc, aligned allocation, operator new) made by
// this process while counting is on. Linking flipnet_allocation_counter into a test binary
// interposes those functions (through ports/linux/heap_call_counter.cc); the counts are how tests
// prove a code path never allocates.
#pragma once

#include <cstddef>

namespace flipnet::testing {

void start_counting_allocations();
// Stops counting; returns the number of allocations (of any kind) since start.
size_t stop_counting_allocations();

// RAII helper: counts allocations within a scope.
class AllocationCounter {
 public:
  AllocationCounter() { start_counting_allocations(); }
  ~AllocationCounter() {
    if (!stopped_) stop_counting_allocations();
  }
  size_t stop() {
    stopped_ = true;
    return stop_counting_allocations();
  }

 private:
  bool stopped_ = false;
};

}  // namespace flipnet::testing

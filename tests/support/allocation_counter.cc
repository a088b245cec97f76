// The tests' allocation counter is the Linux port's heap call counter (ports/linux/
// heap_call_counter.cc interposes the heap, or uses ASan's hooks), counting allocations only.
#include "tests/support/allocation_counter.h"

#include "ports/linux/heap_call_counter.h"

namespace flipnet::testing {

void start_counting_allocations() {
  linux_port::start_counting_heap_calls();
}

size_t stop_counting_allocations() {
  return static_cast<size_t>(linux_port::stop_counting_heap_calls().allocations);
}

}  // namespace flipnet::testing

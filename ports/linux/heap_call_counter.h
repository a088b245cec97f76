// Counts this process's calls into the heap (malloc, calloc, realloc, the aligned allocators and
// operator new as allocations; free and operator delete of a non-null pointer as frees) while
// counting is on. Linking ports/linux/heap_call_counter.cc (target flipnet_heap_call_counter)
// interposes those functions, so only programs that measure heap use link it: flipnet-latency
// and the tests. Under AddressSanitizer the sanitizer's allocation hooks count instead.
#pragma once

#include <cstdint>

namespace flipnet::linux_port {

struct HeapCallCount {
  uint64_t allocations = 0;
  uint64_t frees = 0;
  uint64_t total() const { return allocations + frees; }
};

// Zeroes the counts and starts counting (every thread's calls).
void start_counting_heap_calls();
// Stops counting; the counts since start.
HeapCallCount stop_counting_heap_calls();
// The counts since start, counting on.
HeapCallCount heap_calls_so_far();
// How the calls are seen: "interposed allocator" or "sanitizer allocation hooks".
const char* heap_call_counter_method();

}  // namespace flipnet::linux_port

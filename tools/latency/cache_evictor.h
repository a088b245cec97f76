// --cold-cache: between two steps (outside the timed region) a read over a buffer larger than
// the last-level cache pushes the policy's weights, arena and code out of every cache level and
// its pages out of the TLB, the way an ECU's other tasks do between two control periods.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace flipnet::tools::latency {

// The largest cache the system reports (sysconf _SC_LEVEL{3,2,1}_..., then /sys), 0 if none.
size_t largest_cache_bytes();

// Twice the largest cache, within [8 MiB, 256 MiB] (a VM may report a whole host socket's L3);
// 32 MiB when no cache size is known.
size_t default_evict_bytes();

class CacheEvictor {
 public:
  // Allocates and touches `bytes` now, at init, so the run takes no page fault for it.
  explicit CacheEvictor(size_t bytes);
  // Reads one word of every cache line of the buffer.
  void evict();
  size_t bytes() const { return buffer_.size() * sizeof(uint64_t); }

 private:
  std::vector<uint64_t> buffer_;
  size_t stride_ = 8;  // words per cache line
  volatile uint64_t sink_ = 0;
};

}  // namespace flipnet::tools::latency

// What a real-time loop asks of Linux before its first cycle (docs/ecu.md, "Real time"): memory
// locked and prefaulted so no page fault lands in a cycle, SCHED_FIFO at a priority, and a CPU.
// Each step that the system does not permit is reported and skipped, never fatal: the loop runs
// degraded in timing, and says so, as ros2_control does.
#pragma once

#include <cstddef>

namespace flipnet::linux_port {

struct RealtimeRequest {
  int fifo_priority = 0;  // 1-99 for SCHED_FIFO; 0 keeps the default scheduler
  int cpu = -1;           // >= 0: pin the calling thread to that CPU
  size_t stack_prefault_bytes = size_t{256} * 1024;
};

struct RealtimeResult {
  bool memory_locked = false;
  bool fifo = false;
  bool pinned = false;
  int warning_count = 0;
  char warnings[4][192] = {};  // what was not permitted and why, for the log
};

// Applies `request` to the calling thread (and mlockall to the process).
RealtimeResult apply_realtime_setup(const RealtimeRequest& request);

}  // namespace flipnet::linux_port

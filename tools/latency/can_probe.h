// --can: sensor frame in -> actuator frame out, measured against a running flipnet-ecu --trigger
// on a CAN interface. Each exchange sends the blob's receive messages (the trigger last) and
// waits for one frame of every send message. The interval runs from the kernel's receive stamp
// of our own trigger frame, looped back to a second socket (the stamp the ECU's socket gets for
// the same frame), to the kernel's receive stamp of the ECU's last actuator frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ports/linux/heap_call_counter.h"
#include "runtime/can/io_binding.h"
#include "tools/latency/cache_evictor.h"
#include "tools/latency/input_rows.h"
#include "tools/latency/progress.h"
#include "tools/latency/resource_usage.h"

namespace flipnet::tools::latency {

struct CanProbeConfig {
  std::string interface;
  uint32_t trigger = 0;  // a receive message of the binding
  size_t warmup = 0;
  size_t steps = 1;
  int64_t period_ns = 10000000;  // exchanges start on this absolute grid
  int64_t peer_timeout_ns = 100000000;
  int64_t connect_timeout_ns = 10000000000;
  CacheEvictor* evictor = nullptr;
  Progress* progress = nullptr;
};

struct CanProbeRun {
  explicit CanProbeRun(size_t steps);  // sizes the per-exchange arrays before the run

  // One entry per measured exchange, -1 for one without an answer within the peer timeout.
  std::vector<int64_t> latency_ns;    // kernel stamp of our trigger -> of the last actuator frame
  std::vector<int64_t> from_send_ns;  // clock read before send() -> last actuator frame's stamp
  size_t connect_attempts = 0;        // exchanges until the ECU's first frame, and the one after it
  uint64_t warmup_lost = 0;
  uint64_t lost = 0;  // measured exchanges without an answer
  uint64_t unexpected_frames =
      0;  // actuator frames that answered no exchange (late, timeout cycles)
  uint64_t own_frames_missing = 0;  // answered exchanges whose own looped-back frame was not seen
  uint64_t missing_kernel_stamps = 0;  // frames the kernel gave no stamp (stamped at the drain)
  uint64_t send_failures = 0;
  uint64_t frames_sent = 0;     // every sensor frame, connect and warm-up included
  uint64_t answered_total = 0;  // exchanges answered, warm-up included (connect is not)
  uint64_t values_moved_into_range = 0;
  uint64_t skipped_periods = 0;
  FaultCount faults;
  linux_port::HeapCallCount heap;
  ResourceSample after;
};

// Opens the sockets, waits for the ECU's first frame (connect), runs config.warmup then
// config.steps exchanges on `rows` (cycled). Throws ToolError naming the interface when a socket
// cannot be opened or the ECU never answers.
void run_can_probe(const can::IoBinding& binding, const InputRows& rows,
                   const CanProbeConfig& config, CanProbeRun* run);

}  // namespace flipnet::tools::latency

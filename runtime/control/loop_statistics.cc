#include "runtime/control/loop_statistics.h"

namespace flipnet::control {

void LoopStatistics::init() {
  // Assigning a fresh object would need a 160 KiB temporary; zero the fields in place instead.
  cycles = policy_cycles = safe_cycles = deadline_misses = skipped_periods = 0;
  timeout_cycles = stale_cycles = invalid_input_cycles = e2e_fault_cycles = 0;
  non_finite_outputs = bus_off_cycles = link_down_cycles = policy_resets = 0;
  clamped_actions = drain_bound_hits = 0;
  frames_received = frames_accepted = frames_not_bound = frames_wrong_format = 0;
  e2e_rejections = frames_sent = frames_dropped = 0;
  for (uint32_t s = 0; s < kEcuStateCount; ++s) {
    cycles_in_state[s] = 0;
    time_in_state_ns[s] = 0;
  }
  transition_count = 0;
  wake_latency.init(1000);
  compute_time.init(1000);
  cycle_time.init(1000);
  input_age.init(10000);
}

}  // namespace flipnet::control

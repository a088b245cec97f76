// Everything the control loop counts and times, in fixed storage (about 160 KiB, most of it four
// histograms), written only by the loop. The summary at shutdown reads it after the loop stopped.
// Every cycle is accounted for: cycles == policy_cycles + safe_cycles, and deadline misses are
// among the safe cycles.
#pragma once

#include <cstdint>

#include "runtime/control/ecu_state.h"
#include "runtime/control/latency_histogram.h"

namespace flipnet::control {

struct StateTransition {
  uint64_t cycle = 0;
  int64_t time_ns = 0;
  EcuState from = EcuState::kInit;
  EcuState to = EcuState::kInit;
  uint32_t faults = 0;
};

struct LoopStatistics {
  static constexpr uint32_t kKeptTransitions = 64;

  uint64_t cycles = 0;
  uint64_t policy_cycles = 0;  // the policy's action went out
  uint64_t safe_cycles = 0;    // the safe action went out
  uint64_t deadline_misses = 0;
  uint64_t skipped_periods = 0;  // grid points skipped after overruns (periodic mode)
  uint64_t timeout_cycles = 0;   // trigger mode: cycles run because no trigger came in time
  uint64_t stale_cycles = 0;     // cycles out of INIT with an input older than its timeout
  uint64_t invalid_input_cycles = 0;
  uint64_t e2e_fault_cycles = 0;
  uint64_t non_finite_outputs = 0;
  uint64_t bus_off_cycles = 0;
  uint64_t link_down_cycles = 0;
  uint64_t policy_resets = 0;  // window cleared after an input fault
  uint64_t clamped_actions = 0;
  uint64_t drain_bound_hits = 0;  // cycles that left frames queued (max_drain reached)

  uint64_t frames_received = 0;   // frames drained, bound or not
  uint64_t frames_accepted = 0;   // decoded into the observation
  uint64_t frames_not_bound = 0;  // other ids (the filters normally keep these out)
  uint64_t frames_wrong_format = 0;
  uint64_t e2e_rejections = 0;
  uint64_t frames_sent = 0;
  uint64_t frames_dropped = 0;  // send calls that failed

  uint64_t cycles_in_state[kEcuStateCount] = {};
  int64_t time_in_state_ns[kEcuStateCount] = {};
  uint64_t transition_count = 0;
  StateTransition transitions[kKeptTransitions] = {};  // the first kKeptTransitions

  LatencyHistogram wake_latency;  // woke - scheduled (periodic) or - trigger arrival
  LatencyHistogram compute_time;  // input check and policy step (decoding is in the drain;
                                  // encoding and sending follow the deadline check)
  LatencyHistogram cycle_time;    // woke to the last frame sent
  LatencyHistogram input_age;     // wake-up - arrival of the oldest input used

  void init();  // zeroes every counter, sets the histogram bins (1 us; input age 10 us)
};

}  // namespace flipnet::control

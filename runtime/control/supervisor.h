// The loop's state machine, apart from any I/O so every transition is a plain function call in
// the tests. One call per cycle with what the cycle saw; it answers with the state the cycle ends
// in and whether the policy's action may go out. Rules (docs/ecu.md, "States"):
//   INIT      -> WARMUP   once every input has been received (and the cycle has no other fault)
//   WARMUP    -> RUN      the window is full and the cycle is good
//   any       -> DEGRADED a fault (a single deadline miss or late trigger is not one;
//                         miss_limit misses in a row are)
//   DEGRADED  -> RUN      after recover_cycles fault-free cycles in a row, the window full
// A good cycle: no fault bit (deadline met included) and the window full. Recovering from an
// input fault (which resets the window) so takes max(recover_cycles, obs_len) cycles.
#pragma once

#include <cstdint>

#include "runtime/control/ecu_state.h"

namespace flipnet::control {

struct SupervisorConfig {
  uint32_t recover_cycles = 10;  // fault-free cycles in a row that end DEGRADED (>= 1)
  uint32_t miss_limit = 3;       // deadline misses in a row that are a fault (>= 1)
};

struct CycleObservation {
  uint32_t faults = 0;           // FaultBit set, kFaultDeadlineMissed included
  bool inputs_received = false;  // every input has had at least one frame since start
  bool window_full = false;      // the policy has obs_len observations since its last reset
};

struct SupervisorDecision {
  EcuState state = EcuState::kInit;  // the state this cycle ends in
  bool send_policy_action = false;   // else the safe action goes out
  uint32_t faults = 0;               // the cycle's faults, kFaultDeadlineStreak added if reached
};

class Supervisor {
 public:
  void init(const SupervisorConfig& config);
  SupervisorDecision on_cycle(const CycleObservation& cycle);
  // Shutdown: no cycle follows; the state stays STOPPED.
  void stop() { state_ = EcuState::kStopped; }

  EcuState state() const { return state_; }

 private:
  SupervisorConfig config_;
  EcuState state_ = EcuState::kInit;
  uint32_t good_streak_ = 0;
  uint32_t miss_streak_ = 0;
};

}  // namespace flipnet::control

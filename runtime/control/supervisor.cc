#include "runtime/control/supervisor.h"

namespace flipnet::control {

void Supervisor::init(const SupervisorConfig& config) {
  config_ = config;
  if (config_.recover_cycles == 0) config_.recover_cycles = 1;
  if (config_.miss_limit == 0) config_.miss_limit = 1;
  state_ = EcuState::kInit;
  good_streak_ = 0;
  miss_streak_ = 0;
}

SupervisorDecision Supervisor::on_cycle(const CycleObservation& cycle) {
  SupervisorDecision decision;
  uint32_t faults = cycle.faults;
  miss_streak_ = (faults & kFaultDeadlineMissed) != 0 ? miss_streak_ + 1 : 0;
  if (miss_streak_ >= config_.miss_limit) faults |= kFaultDeadlineStreak;
  decision.faults = faults;

  good_streak_ = faults == 0 ? good_streak_ + 1 : 0;
  const bool good = faults == 0 && cycle.window_full;
  // A lone miss or a late trigger costs this cycle its action, not the state.
  const uint32_t state_faults = faults & ~kCycleOnlyFaults;

  switch (state_) {
    case EcuState::kInit:
      // Inputs that never arrived are INIT's own condition, not a fault to recover from.
      if (cycle.inputs_received) {
        if (state_faults != 0) {
          state_ = EcuState::kDegraded;
        } else {
          state_ = good ? EcuState::kRun : EcuState::kWarmup;
        }
      }
      break;
    case EcuState::kWarmup:
      if (state_faults != 0) {
        state_ = EcuState::kDegraded;
      } else if (good) {
        state_ = EcuState::kRun;
      }
      break;
    case EcuState::kRun:
      if (state_faults != 0) state_ = EcuState::kDegraded;
      break;
    case EcuState::kDegraded:
      if (good && good_streak_ >= config_.recover_cycles) state_ = EcuState::kRun;
      break;
    case EcuState::kStopped:
      break;
  }
  decision.state = state_;
  decision.send_policy_action = state_ == EcuState::kRun && good;
  return decision;
}

}  // namespace flipnet::control

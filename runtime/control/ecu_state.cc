#include "runtime/control/ecu_state.h"

namespace flipnet::control {

const char* ecu_state_name(EcuState state) {
  switch (state) {
    case EcuState::kInit:
      return "INIT";
    case EcuState::kWarmup:
      return "WARMUP";
    case EcuState::kRun:
      return "RUN";
    case EcuState::kDegraded:
      return "DEGRADED";
    case EcuState::kStopped:
      return "STOPPED";
  }
  return "UNKNOWN";
}

const char* fault_bit_name(uint32_t bit) {
  switch (bit) {
    case kFaultStaleInput:
      return "stale input";
    case kFaultE2e:
      return "E2E failure";
    case kFaultInvalidInput:
      return "invalid input";
    case kFaultBusOff:
      return "bus-off";
    case kFaultLinkDown:
      return "link down";
    case kFaultDeadlineStreak:
      return "deadline misses in a row";
    case kFaultNonFiniteOutput:
      return "non-finite output";
    case kFaultDeadlineMissed:
      return "deadline missed";
    case kFaultNoTrigger:
      return "no trigger frame in the period";
    default:
      return "";
  }
}

}  // namespace flipnet::control

// What the control loop tells its reporter, one fixed-size record per event (EventRing).
#pragma once

#include <cstdint>

#include "runtime/control/ecu_state.h"

namespace flipnet::control {

enum class LoopEventKind : uint8_t {
  kStateChange,     // from -> to, with the faults of the cycle that caused it
  kDeadlineMiss,    // count: misses since the last such event; value: the worst, ns late
  kSkippedPeriods,  // value: grid points skipped after an overrun
};

struct LoopEvent {
  LoopEventKind kind = LoopEventKind::kStateChange;
  EcuState from = EcuState::kInit;
  EcuState to = EcuState::kInit;
  uint32_t faults = 0;  // FaultBit set
  uint32_t input = 0;   // kStateChange with kFaultStaleInput/kFaultInvalidInput: the slot
  uint64_t cycle = 0;
  int64_t time_ns = 0;  // the cycle's start, on the loop's clock
  int64_t value = 0;
  uint64_t count = 0;
};

}  // namespace flipnet::control

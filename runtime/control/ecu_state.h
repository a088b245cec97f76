// The states of the ECU control loop and the faults that move it between them (docs/ecu.md,
// "States"). The numeric values are on the bus: they are the FLIPNET_State signal of the
// status frame, so they never change meaning.
#pragma once

#include <cstdint>

namespace flipnet::control {

enum class EcuState : uint8_t {
  kInit = 0,      // not every input received yet: safe action
  kWarmup = 1,    // inputs good, observation window filling: safe action
  kRun = 2,       // the policy's action goes out
  kDegraded = 3,  // a fault, or recovering from one: safe action
  kStopped = 4,   // stopping on a signal: the status frame before the last safe action
};
constexpr uint32_t kEcuStateCount = 5;

const char* ecu_state_name(EcuState state);  // "INIT", "WARMUP", "RUN", "DEGRADED", "STOPPED"

// What made a cycle not good; a cycle may have several (a bit set).
enum FaultBit : uint32_t {
  kFaultStaleInput = 1u << 0,       // an input older than its timeout (or never received)
  kFaultE2e = 1u << 1,              // a message's E2E checks failed e2e_fault_limit times in a row
  kFaultInvalidInput = 1u << 2,     // a decoded input not finite or outside its signal's range
  kFaultBusOff = 1u << 3,           // the CAN controller is bus-off
  kFaultLinkDown = 1u << 4,         // the interface is down or gone
  kFaultDeadlineStreak = 1u << 5,   // miss_limit deadline misses in a row
  kFaultNonFiniteOutput = 1u << 6,  // the policy produced NaN or infinity
  kFaultDeadlineMissed = 1u << 7,   // this cycle's action was not ready by its deadline
  kFaultNoTrigger = 1u << 8,        // trigger mode: the period passed without a trigger frame
};
constexpr uint32_t kFaultBitCount = 9;

// Faults that cost one cycle its action but not the state: the next cycle may be fine.
constexpr uint32_t kCycleOnlyFaults = kFaultDeadlineMissed | kFaultNoTrigger;

// Faults that make the observation window untrustworthy: the loop resets the policy on them.
constexpr uint32_t kInputFaults = kFaultStaleInput | kFaultE2e | kFaultInvalidInput;

const char* fault_bit_name(uint32_t bit);  // "stale input", ... for one bit; "" otherwise

}  // namespace flipnet::control

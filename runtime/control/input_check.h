// The per-cycle verdict on the observation the loop is about to step on: every input received,
// fresh (the binding's per-message timeout, or one limit for all), finite and inside its
// signal's DBC range; and no E2E-protected message failing its checks e2e_fault_limit times in a
// row. Built once from the binding (slot -> signal), then a fixed scan over obs_dim slots.
#pragma once

#include <cstdint>

#include "runtime/can/io_binding.h"
#include "runtime/can/io_section_format.h"
#include "runtime/can/observation_slots.h"
#include "runtime/status.h"

namespace flipnet::control {

constexpr uint32_t kNoInput = 0xFFFFFFFFu;

struct InputVerdict {
  uint32_t faults = 0;            // kFaultStaleInput | kFaultInvalidInput | kFaultE2e
  bool all_received = false;      // every slot has had a frame since start
  uint32_t first_bad = kNoInput;  // the first slot at fault (stale or invalid), for the report
  int64_t oldest_age_ns = 0;      // now - arrival of the oldest input (all_received only)
};

class InputCheck {
 public:
  // stale_ns > 0 replaces every message's timeout; e2e_fault_limit >= 1.
  Status init(const can::IoBinding& binding, int64_t stale_ns, uint32_t e2e_fault_limit);
  void reset_e2e_streaks();

  // Called by the drain for every frame of a bound E2E message, accepted or rejected.
  void note_e2e_result(uint32_t message, bool accepted);

  InputVerdict check(const can::ObservationSlots& slots, int64_t now_ns) const;

  // The receive signal (index into binding.signals) that feeds observation slot `slot`.
  uint32_t signal_of_slot(uint32_t slot) const { return slot_signal_[slot]; }

 private:
  const can::IoBinding* binding_ = nullptr;
  uint32_t obs_count_ = 0;
  int64_t stale_ns_ = 0;
  uint32_t e2e_fault_limit_ = 3;
  uint32_t slot_signal_[blob::kMaxIoSignals] = {};
  float low_[blob::kMaxIoSignals] = {};  // the DBC range as the decoded float compares with it
  float high_[blob::kMaxIoSignals] = {};
  bool ranged_[blob::kMaxIoSignals] = {};
  uint32_t e2e_streak_[blob::kMaxIoMessages] = {};
};

}  // namespace flipnet::control

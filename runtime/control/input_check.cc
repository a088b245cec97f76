#include "runtime/control/input_check.h"

#include <cmath>

#include "runtime/control/ecu_state.h"

namespace flipnet::control {

Status InputCheck::init(const can::IoBinding& binding, int64_t stale_ns, uint32_t e2e_fault_limit) {
  if (!binding.prepared()) return Status::Error(ErrorCode::kNotInitialized, "InputCheck binding");
  if (stale_ns < 0) return Status::Error(ErrorCode::kBadArgument, "stale limit");
  if (e2e_fault_limit == 0) return Status::Error(ErrorCode::kBadArgument, "E2E fault limit");
  binding_ = &binding;
  obs_count_ = binding.header->obs_count;
  stale_ns_ = stale_ns;
  e2e_fault_limit_ = e2e_fault_limit;
  for (uint32_t i = 0; i < binding.signal_count; ++i) {
    const blob::SignalRecord& s = binding.signals[i];
    if (!binding.is_receive(s.message_index)) continue;
    slot_signal_[s.model_index] = i;
    ranged_[s.model_index] = can::has_range(s.layout);
    // The slot holds float(physical); rounding the bounds the same way keeps a value sent at
    // exactly the minimum or maximum inside.
    low_[s.model_index] = static_cast<float>(s.layout.minimum);
    high_[s.model_index] = static_cast<float>(s.layout.maximum);
  }
  reset_e2e_streaks();
  return Status::Ok();
}

void InputCheck::reset_e2e_streaks() {
  for (uint32_t& streak : e2e_streak_) streak = 0;
}

void InputCheck::note_e2e_result(uint32_t message, bool accepted) {
  if (message >= blob::kMaxIoMessages) return;
  e2e_streak_[message] = accepted ? 0 : e2e_streak_[message] + 1;
}

InputVerdict InputCheck::check(const can::ObservationSlots& slots, int64_t now_ns) const {
  InputVerdict verdict;
  verdict.all_received = true;
  const float* values = slots.values().data;
  for (uint32_t slot = 0; slot < obs_count_; ++slot) {
    uint32_t fault = 0;
    if (!slots.ever_received(slot)) {
      verdict.all_received = false;
      fault = kFaultStaleInput;
    } else {
      const int64_t age = now_ns - slots.received_ns(slot);
      if (age > verdict.oldest_age_ns) verdict.oldest_age_ns = age;
      const bool fresh = stale_ns_ > 0 ? age <= stale_ns_ : slots.is_fresh(slot, now_ns);
      if (!fresh) fault = kFaultStaleInput;
      const float v = values[slot];
      if (!std::isfinite(v) || (ranged_[slot] && (v < low_[slot] || v > high_[slot])))
        fault |= kFaultInvalidInput;
    }
    if (fault != 0 && verdict.first_bad == kNoInput) verdict.first_bad = slot;
    verdict.faults |= fault;
  }
  if (!verdict.all_received) verdict.oldest_age_ns = 0;
  for (uint32_t m = 0; m < binding_->message_count; ++m) {
    if (e2e_streak_[m] >= e2e_fault_limit_) verdict.faults |= kFaultE2e;
  }
  return verdict;
}

}  // namespace flipnet::control

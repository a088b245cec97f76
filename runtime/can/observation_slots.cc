#include "runtime/can/observation_slots.h"

#include "runtime/can/signal_codec.h"
#include "runtime/can/signal_layout.h"

namespace flipnet::can {

Status ObservationSlots::init(const IoBinding& binding) {
  if (!binding.prepared())
    return Status::Error(ErrorCode::kNotInitialized, "ObservationSlots::init binding");
  binding_ = &binding;
  obs_count_ = binding.header->obs_count;
  for (uint32_t i = 0; i < binding.signal_count; ++i) {
    const blob::SignalRecord& s = binding.signals[i];
    if (binding.is_receive(s.message_index)) slot_message_[s.model_index] = s.message_index;
  }
  reset();
  return Status::Ok();
}

void ObservationSlots::reset() {
  for (uint32_t i = 0; i < blob::kMaxIoSignals; ++i) {
    values_[i] = 0.0f;
    received_ns_[i] = 0;
    received_[i] = false;
  }
  for (uint32_t m = 0; m < blob::kMaxIoMessages; ++m) {
    check_[m] = E2eP05CheckState();
    rejected_[m] = 0;
  }
}

FrameVerdict ObservationSlots::accept(const CanFrame& frame, int64_t now_ns, uint32_t* matched) {
  if (matched != nullptr) *matched = kNoMessage;
  if (binding_ == nullptr) return FrameVerdict::kNotBound;
  const uint32_t m = binding_->find_message(frame.id, frame.extended != 0);
  if (m == kNoMessage || !binding_->is_receive(m)) return FrameVerdict::kNotBound;
  if (matched != nullptr) *matched = m;
  const blob::MessageRecord& message = binding_->messages[m];
  if (frame.fd != message.fd || frame.length != message.length) return FrameVerdict::kWrongFormat;
  const ByteSpan payload = payload_of(frame);
  if (binding_->has_e2e(m)) {
    // The binding fixed config and length at prepare, so the check cannot refuse its input.
    if (!e2e_p05_check(message.e2e, &check_[m], payload, true).ok()) {
      ++rejected_[m];
      return FrameVerdict::kE2eRejected;
    }
    const E2eP05Status status = check_[m].status;
    if (status != E2eP05Status::kOk && status != E2eP05Status::kOkSomeLost) {
      ++rejected_[m];
      return FrameVerdict::kE2eRejected;
    }
  }
  for (uint32_t i = message.first_signal; i < message.first_signal + message.signal_count; ++i) {
    const blob::SignalRecord& s = binding_->signals[i];
    double physical = 0.0;
    if (!decode_signal(s.layout, payload, &physical).ok()) return FrameVerdict::kWrongFormat;
    values_[s.model_index] = physical_to_float32(physical);
    received_ns_[s.model_index] = now_ns;
    received_[s.model_index] = true;
  }
  return FrameVerdict::kUpdated;
}

bool ObservationSlots::fresh_since(bool received, int64_t since_ns, uint32_t message,
                                   int64_t now_ns) const {
  if (!received) return false;
  const int64_t timeout_ns = int64_t{binding_->messages[message].timeout_ms} * 1000000;
  return now_ns - since_ns <= timeout_ns;
}

bool ObservationSlots::is_fresh(uint32_t slot, int64_t now_ns) const {
  if (binding_ == nullptr || slot >= obs_count_) return false;
  return fresh_since(received_[slot], received_ns_[slot], slot_message_[slot], now_ns);
}

bool ObservationSlots::message_is_fresh(uint32_t message, int64_t now_ns) const {
  if (binding_ == nullptr || message >= binding_->message_count || !binding_->is_receive(message))
    return false;
  // All signals of a message are written together, so its first one speaks for it.
  const uint32_t slot = binding_->signals[binding_->messages[message].first_signal].model_index;
  return is_fresh(slot, now_ns);
}

bool ObservationSlots::all_fresh(int64_t now_ns) const {
  if (binding_ == nullptr) return false;
  for (uint32_t slot = 0; slot < obs_count_; ++slot) {
    if (!is_fresh(slot, now_ns)) return false;
  }
  return true;
}

}  // namespace flipnet::can

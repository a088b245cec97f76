#include "runtime/can/action_frames.h"

#include "runtime/can/signal_codec.h"

namespace flipnet::can {

Status ActionFrames::init(const IoBinding& binding) {
  if (!binding.prepared())
    return Status::Error(ErrorCode::kNotInitialized, "ActionFrames::init binding");
  binding_ = &binding;
  frame_count_ = 0;
  for (uint32_t m = 0; m < binding.message_count; ++m) {
    if (!binding.is_receive(m)) ++frame_count_;
  }
  reset();
  return Status::Ok();
}

void ActionFrames::reset() {
  for (E2eP05ProtectState& state : protect_) state = E2eP05ProtectState();
}

Status ActionFrames::encode_actions(Span<const float> actions, Span<CanFrame> frames,
                                    EncodeReport* report, Span<uint8_t> clamped) {
  if (binding_ == nullptr) return Status::Error(ErrorCode::kNotInitialized, "ActionFrames");
  const uint32_t action_count = binding_->header->action_count;
  if (report == nullptr || actions.size != action_count || frames.size < frame_count_ ||
      (!clamped.empty() && clamped.size < action_count))
    return Status::Error(ErrorCode::kBadArgument, "ActionFrames::encode_actions");
  for (uint32_t a = 0; a < action_count; ++a) {
    if (actions[a] != actions[a]) return Status::Error(ErrorCode::kValueIsNaN, "action", a);
  }
  *report = EncodeReport();
  for (uint32_t m = 0; m < binding_->message_count; ++m) {
    if (binding_->is_receive(m)) continue;
    const blob::MessageRecord& message = binding_->messages[m];
    CanFrame& frame = frames[report->frame_count++];
    frame = CanFrame();
    frame.id = message.id;
    frame.extended = message.extended;
    frame.fd = message.fd;
    frame.length = message.length;
    for (uint32_t i = message.first_signal; i < message.first_signal + message.signal_count; ++i) {
      const blob::SignalRecord& s = binding_->signals[i];
      bool was_clamped = false;
      // Layout, payload and value were checked above or at prepare: this cannot fail.
      FLIPNET_RETURN_IF_ERROR(encode_signal(s.layout, actions[s.model_index], frame, &was_clamped));
      if (was_clamped) ++report->clamped_count;
      if (!clamped.empty()) clamped[s.model_index] = was_clamped ? 1 : 0;
    }
    if (binding_->has_e2e(m))
      FLIPNET_RETURN_IF_ERROR(e2e_p05_protect(message.e2e, &protect_[m], payload_of(frame)));
  }
  return Status::Ok();
}

}  // namespace flipnet::can

// The send side of a CAN binding: model actions -> one frame per bound send message, each signal
// encoded with the codec's clamp (reported, never wrapped) and the frame E2E-protected when its
// message says so. Holds only the per-message E2E counters, in fixed storage; no heap.
#pragma once

#include <cstdint>

#include "runtime/can/can_frame.h"
#include "runtime/can/e2e_profile05.h"
#include "runtime/can/io_binding.h"
#include "runtime/can/io_section_format.h"
#include "runtime/span.h"
#include "runtime/status.h"

namespace flipnet::can {

struct EncodeReport {
  uint32_t frame_count = 0;    // frames written to the front of `frames`
  uint32_t clamped_count = 0;  // actions that lay outside their signal's range or bit width
};

class ActionFrames {
 public:
  // Binds to a prepared binding (which must outlive this object); counters start at 0.
  Status init(const IoBinding& binding);
  void reset();  // AUTOSAR ProtectInit for every send message

  uint32_t frame_count() const { return frame_count_; }  // send messages of the binding

  // Writes frame_count() frames, in binding order, to `frames` (which must hold that many).
  // `actions` holds action_dim values; `clamped`, if not empty, gets 1 per clamped action index.
  // A NaN action is refused (kValueIsNaN) before any frame or E2E counter changes.
  Status encode_actions(Span<const float> actions, Span<CanFrame> frames, EncodeReport* report,
                        Span<uint8_t> clamped = {});

 private:
  const IoBinding* binding_ = nullptr;
  uint32_t frame_count_ = 0;
  E2eP05ProtectState protect_[blob::kMaxIoMessages] = {};
};

}  // namespace flipnet::can

// The receive side of a CAN binding: one slot per model input holding the last decoded value and
// when it arrived, plus per receive message the E2E check state. Fixed storage sized by the
// format's caps (blob::kMaxIoSignals, kMaxIoMessages), so it lives in static memory or on a
// stack with no heap; accept() costs one scan over the bound messages and one decode per signal.
#pragma once

#include <cstdint>

#include "runtime/can/can_frame.h"
#include "runtime/can/e2e_profile05.h"
#include "runtime/can/io_binding.h"
#include "runtime/can/io_section_format.h"
#include "runtime/span.h"
#include "runtime/status.h"

namespace flipnet::can {

// What accept() did with a frame.
enum class FrameVerdict : uint8_t {
  kUpdated,      // decoded into its slots, which now carry this frame's receive time
  kNotBound,     // no receive message of the binding has this (id, extended): ignored
  kWrongFormat,  // bound, but the frame kind (classic/FD) or length differs: slots untouched
  kE2eRejected,  // E2E check not OK/OKSOMELOST (corrupt, repeated, out of sequence): untouched
};

class ObservationSlots {
 public:
  // Binds to a prepared binding (which must outlive this object) and clears every slot.
  Status init(const IoBinding& binding);
  // Forgets every value, receive time and E2E counter (AUTOSAR CheckInit).
  void reset();

  // `matched`, if given, gets the bound message the frame matched (kNoMessage when kNotBound),
  // so a caller never repeats the lookup.
  FrameVerdict accept(const CanFrame& frame, int64_t now_ns, uint32_t* matched = nullptr);

  // A slot is fresh once a frame filled it and for timeout_ms after (now_ns - received <=
  // timeout; a clock reading before the receive time counts as fresh).
  bool is_fresh(uint32_t slot, int64_t now_ns) const;
  bool message_is_fresh(uint32_t message, int64_t now_ns) const;
  bool all_fresh(int64_t now_ns) const;  // every slot: the policy may step on values()

  // The observation vector, obs_dim values in model order (0 before the first frame).
  Span<const float> values() const { return {values_, obs_count_}; }
  int64_t received_ns(uint32_t slot) const { return received_ns_[slot]; }
  bool ever_received(uint32_t slot) const { return received_[slot]; }
  // Result of the last E2E check of a receive message (kError before the first frame).
  E2eP05Status e2e_status(uint32_t message) const { return check_[message].status; }
  uint32_t e2e_rejections(uint32_t message) const { return rejected_[message]; }

 private:
  bool fresh_since(bool received, int64_t since_ns, uint32_t message, int64_t now_ns) const;

  const IoBinding* binding_ = nullptr;
  uint32_t obs_count_ = 0;
  float values_[blob::kMaxIoSignals] = {};
  int64_t received_ns_[blob::kMaxIoSignals] = {};
  bool received_[blob::kMaxIoSignals] = {};
  uint32_t slot_message_[blob::kMaxIoSignals] = {};  // slot -> message, for its timeout
  E2eP05CheckState check_[blob::kMaxIoMessages] = {};
  uint32_t rejected_[blob::kMaxIoMessages] = {};
};

}  // namespace flipnet::can

// BlobView -> IoBinding: the prepare step of the CAN binding (the kIo section). Checks every
// record once, at start, so receiving and sending never re-validate: ids and lengths legal for
// their frame kind, each signal inside its message and clear of the E2E header, E2E configs valid,
// no two messages with one (id, extended) or one name, every model input and output bound exactly
// once, and each DBC name terminated and printable. Like Model it holds pointers into the blob and
// never changes after prepare.
#pragma once

#include <cstdint>

#include "runtime/blob_view.h"
#include "runtime/can/io_section_format.h"
#include "runtime/model.h"
#include "runtime/status.h"

namespace flipnet::can {

constexpr uint32_t kNoMessage = 0xFFFFFFFFu;
constexpr uint32_t kNoSignal = 0xFFFFFFFFu;

struct IoBinding {
  const blob::IoHeader* header = nullptr;  // null until prepared
  const blob::MessageRecord* messages = nullptr;
  const blob::SignalRecord* signals = nullptr;
  uint32_t message_count = 0;
  uint32_t signal_count = 0;
  const char* names = nullptr;  // the name table, null when the blob carries no names

  bool prepared() const { return header != nullptr; }
  // The message bound to (id, extended), or kNoMessage. A linear scan over at most
  // blob::kMaxIoMessages records: a fixed worst case, no sorting or hashing to trust.
  uint32_t find_message(uint32_t id, bool extended) const;
  bool is_receive(uint32_t message) const {
    return messages[message].direction == static_cast<uint8_t>(blob::IoDirection::kReceive);
  }
  bool has_e2e(uint32_t message) const {
    return messages[message].e2e_profile == static_cast<uint8_t>(blob::E2eProfile::kProfile05);
  }

  // DBC names as the exporter wrote them ("LK_Sensors", "LateralError"); "" when the blob has no
  // name table or the index is out of range, so diagnostics can always print them.
  bool has_names() const { return names != nullptr; }
  const char* message_name(uint32_t message) const;
  const char* signal_name(uint32_t signal) const;
  // The message with this DBC name, or kNoMessage (also for null, "" and a blob without names).
  // A linear scan with string compares: meant for start-up, e.g. a --trigger option.
  uint32_t find_message_by_name(const char* name) const;
  // The SignalRecord that feeds observation slot `slot` (receive) or carries action `action`
  // (send), or kNoSignal. Linear scans over the signals, for start-up and diagnostics.
  uint32_t slot_signal(uint32_t slot) const;
  uint32_t action_signal(uint32_t action) const;
};

// Validates the blob's kIo section against `model` (obs_dim, action_dim) and fills `out`.
// kSectionMissing when the blob has no binding. Errors name the record: "I/O message #2".
Status prepare_io_binding(const BlobView& view, const Model& model, IoBinding* out);

}  // namespace flipnet::can

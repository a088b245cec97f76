// BlobView -> IoBinding: the prepare step of the CAN binding (the kIo section). Checks every
// record once, at start, so receiving and sending never re-validate: ids and lengths legal for
// their frame kind, each signal inside its message and clear of the E2E header, E2E configs valid,
// no two messages with one (id, extended), and every model input and output bound exactly once.
// Like Model it holds pointers into the blob and never changes after prepare.
#pragma once

#include <cstdint>

#include "runtime/blob_format.h"
#include "runtime/blob_view.h"
#include "runtime/model.h"
#include "runtime/status.h"

namespace flipnet::can {

constexpr uint32_t kNoMessage = 0xFFFFFFFFu;

struct IoBinding {
  const blob::IoHeader* header = nullptr;  // null until prepared
  const blob::MessageRecord* messages = nullptr;
  const blob::SignalRecord* signals = nullptr;
  uint32_t message_count = 0;
  uint32_t signal_count = 0;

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
};

// Validates the blob's kIo section against `model` (obs_dim, action_dim) and fills `out`.
// kSectionMissing when the blob has no binding. Errors name the record: "I/O message #2".
Status prepare_io_binding(const BlobView& view, const Model& model, IoBinding* out);

}  // namespace flipnet::can

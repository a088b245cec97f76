#include "runtime/can/io_binding.h"

#include <cstring>

#include "runtime/can/can_frame.h"

namespace flipnet::can {
namespace {

constexpr uint32_t kE2eHeaderBytes = 3;  // Profile 05: CRC low, CRC high, counter

bool all_zero(const void* data, size_t size) {
  const auto* bytes = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < size; ++i) {
    if (bytes[i] != 0) return false;
  }
  return true;
}

Status check_message(const blob::MessageRecord& m, uint32_t i) {
  if (m.extended > 1 || m.fd > 1 || m.direction > 1 || !all_zero(m.reserved0, sizeof m.reserved0))
    return Status::Error(ErrorCode::kUnknownEnumValue, "I/O message flags", i);
  if (m.id > (m.extended ? kMaxExtendedId : kMaxStandardId))
    return Status::Error(ErrorCode::kBadCanId, "I/O message", i);
  if (m.fd ? !is_valid_fd_length(m.length) : m.length > kMaxClassicPayload)
    return Status::Error(ErrorCode::kBadPayloadLength, "I/O message", i);
  const bool receive = m.direction == static_cast<uint8_t>(blob::IoDirection::kReceive);
  if (receive ? m.timeout_ms == 0 : m.timeout_ms != 0)
    return Status::Error(ErrorCode::kIoBadTimeout, "I/O message", i);
  if (m.e2e_profile == static_cast<uint8_t>(blob::E2eProfile::kNone)) {
    if (!all_zero(&m.e2e, sizeof m.e2e))
      return Status::Error(ErrorCode::kBadE2eConfig, "I/O message without E2E", i);
  } else if (m.e2e_profile == static_cast<uint8_t>(blob::E2eProfile::kProfile05)) {
    // The whole payload is protected: the check compares against the frame's own length.
    if (!validate_e2e_p05_config(m.e2e).ok() || m.e2e.data_length_bits != 8u * m.length)
      return Status::Error(ErrorCode::kBadE2eConfig, "I/O message", i);
  } else {
    return Status::Error(ErrorCode::kUnknownEnumValue, "I/O message E2E profile", i);
  }
  return Status::Ok();
}

// First and last payload byte a valid signal occupies.
void signal_bytes(const SignalLayout& s, uint32_t* first, uint32_t* last) {
  const uint32_t start = s.byte_order == static_cast<uint8_t>(ByteOrder::kIntel)
                             ? s.start_bit
                             : motorola_msb_position(s.start_bit);
  *first = start / 8;
  *last = (start + s.length - 1) / 8;
}

Status check_signal(const blob::SignalRecord& s, uint32_t i, uint32_t message_count,
                    const blob::MessageRecord* messages) {
  if (s.message_index >= message_count)
    return Status::Error(ErrorCode::kIoIndexOutOfRange, "I/O signal message index", i);
  if (s.reserved != 0) return Status::Error(ErrorCode::kUnknownEnumValue, "I/O signal reserved", i);
  const blob::MessageRecord& m = messages[s.message_index];
  const Status layout = validate_signal_layout(s.layout, m.length);
  if (!layout.ok()) return Status::Error(layout.code, "I/O signal", i);
  if (m.e2e_profile == static_cast<uint8_t>(blob::E2eProfile::kProfile05)) {
    uint32_t first = 0, last = 0;
    signal_bytes(s.layout, &first, &last);
    const uint32_t header = m.e2e.offset_bits / 8u;
    if (first < header + kE2eHeaderBytes && header <= last)
      return Status::Error(ErrorCode::kSignalOverlapsE2eHeader, "I/O signal", i);
  }
  return Status::Ok();
}

// Signals lie grouped by message, in message order, so a frame decodes one contiguous run.
Status check_grouping(const IoBinding& b) {
  uint32_t next = 0;
  for (uint32_t m = 0; m < b.message_count; ++m) {
    const blob::MessageRecord& r = b.messages[m];
    if (r.first_signal != next || r.signal_count == 0 || r.signal_count > b.signal_count - next)
      return Status::Error(ErrorCode::kIoIndexOutOfRange, "I/O message signal range", m);
    for (uint32_t s = r.first_signal; s < r.first_signal + r.signal_count; ++s) {
      if (b.signals[s].message_index != m)
        return Status::Error(ErrorCode::kIoIndexOutOfRange, "I/O signal message index", s);
    }
    next += r.signal_count;
  }
  if (next != b.signal_count)
    return Status::Error(ErrorCode::kIoIndexOutOfRange, "I/O signals no message lists");
  return Status::Ok();
}

// Each observation index 0..obs_dim-1 bound by exactly one receive signal, each action index by
// exactly one send signal.
Status check_model_indices(const IoBinding& b, const Model& model) {
  const blob::IoHeader& h = *b.header;
  if (h.obs_count != model.obs_dim || h.action_count != model.action_dim ||
      uint64_t{h.obs_count} + h.action_count != h.signal_count)
    return Status::Error(ErrorCode::kIoBindingIncomplete, "I/O header counts");
  bool seen[blob::kMaxIoSignals] = {};  // obs indices, then action indices after obs_count
  for (uint32_t i = 0; i < b.signal_count; ++i) {
    const blob::SignalRecord& s = b.signals[i];
    const bool receive = b.is_receive(s.message_index);
    const uint32_t limit = receive ? h.obs_count : h.action_count;
    if (s.model_index >= limit)
      return Status::Error(ErrorCode::kIoIndexOutOfRange, "I/O signal model index", i);
    const uint32_t slot = receive ? s.model_index : h.obs_count + s.model_index;
    if (seen[slot])
      return Status::Error(ErrorCode::kIoBindingIncomplete, "I/O signal bound twice", i);
    seen[slot] = true;
  }
  return Status::Ok();  // counts add up and nothing repeats, so every index is bound
}

bool is_name_char(char c) {
  const auto u = static_cast<uint8_t>(c);
  return u >= blob::kFirstNameChar && u <= blob::kLastNameChar;
}

// One record's name. Offset 0 is "no name": required without a table, refused with one.
Status check_name(const char* table, uint32_t table_bytes, uint32_t offset, const char* where,
                  uint32_t i) {
  if (table_bytes == 0) {
    if (offset != 0) return Status::Error(ErrorCode::kIoNameOutOfBounds, where, i);
    return Status::Ok();
  }
  if (offset == 0) return Status::Error(ErrorCode::kIoNameMissing, where, i);
  if (offset >= table_bytes) return Status::Error(ErrorCode::kIoNameOutOfBounds, where, i);
  if (table[offset] == '\0') return Status::Error(ErrorCode::kIoNameEmpty, where, i);
  for (uint32_t k = offset; k < table_bytes; ++k) {
    if (table[k] == '\0') return Status::Ok();
    if (!is_name_char(table[k])) return Status::Error(ErrorCode::kIoNameNotPrintable, where, i);
  }
  return Status::Error(ErrorCode::kIoNameUnterminated, where, i);
}

// Every name lies in the table and ends there; message names are unique, so a name given on a
// command line finds one message.
Status check_names(const IoBinding& b, const char* table, uint32_t table_bytes) {
  if (table_bytes > 0 && table[0] != '\0')
    return Status::Error(ErrorCode::kUnknownEnumValue, "I/O name table first byte");
  for (uint32_t i = 0; i < b.message_count; ++i) {
    FLIPNET_RETURN_IF_ERROR(
        check_name(table, table_bytes, b.messages[i].name_offset, "I/O message name", i));
  }
  for (uint32_t i = 0; i < b.signal_count; ++i) {
    FLIPNET_RETURN_IF_ERROR(
        check_name(table, table_bytes, b.signals[i].name_offset, "I/O signal name", i));
  }
  if (table_bytes == 0) return Status::Ok();
  for (uint32_t i = 0; i < b.message_count; ++i) {
    for (uint32_t j = 0; j < i; ++j) {
      if (std::strcmp(table + b.messages[i].name_offset, table + b.messages[j].name_offset) == 0)
        return Status::Error(ErrorCode::kIoDuplicateName, "I/O message name", i);
    }
  }
  return Status::Ok();
}

}  // namespace

uint32_t IoBinding::find_message(uint32_t id, bool extended) const {
  const uint8_t ext = extended ? 1 : 0;
  for (uint32_t m = 0; m < message_count; ++m) {
    if (messages[m].id == id && messages[m].extended == ext) return m;
  }
  return kNoMessage;
}

const char* IoBinding::message_name(uint32_t message) const {
  if (names == nullptr || message >= message_count) return "";
  return names + messages[message].name_offset;
}

const char* IoBinding::signal_name(uint32_t signal) const {
  if (names == nullptr || signal >= signal_count) return "";
  return names + signals[signal].name_offset;
}

uint32_t IoBinding::find_message_by_name(const char* name) const {
  if (names == nullptr || name == nullptr || name[0] == '\0') return kNoMessage;
  for (uint32_t m = 0; m < message_count; ++m) {
    if (std::strcmp(names + messages[m].name_offset, name) == 0) return m;
  }
  return kNoMessage;
}

uint32_t IoBinding::slot_signal(uint32_t slot) const {
  for (uint32_t s = 0; s < signal_count; ++s) {
    if (is_receive(signals[s].message_index) && signals[s].model_index == slot) return s;
  }
  return kNoSignal;
}

uint32_t IoBinding::action_signal(uint32_t action) const {
  for (uint32_t s = 0; s < signal_count; ++s) {
    if (!is_receive(signals[s].message_index) && signals[s].model_index == action) return s;
  }
  return kNoSignal;
}

Status prepare_io_binding(const BlobView& view, const Model& model, IoBinding* out) {
  if (out == nullptr) return Status::Error(ErrorCode::kBadArgument, "prepare_io_binding output");
  *out = IoBinding();
  const ByteSpan io = view.io_section();
  if (!view.has_io_section()) return Status::Error(ErrorCode::kSectionMissing, "I/O section");
  if (io.size < sizeof(blob::IoHeader) || view.io_count() != 1)
    return Status::Error(ErrorCode::kSizeMismatch, "I/O section");
  IoBinding b;
  b.header = reinterpret_cast<const blob::IoHeader*>(io.data);
  const blob::IoHeader& h = *b.header;
  if (!all_zero(h.reserved, sizeof h.reserved))
    return Status::Error(ErrorCode::kUnknownEnumValue, "I/O header reserved");
  if (h.message_count == 0 || h.message_count > blob::kMaxIoMessages)
    return Status::Error(ErrorCode::kBadDimension, "I/O message count", h.message_count);
  if (h.signal_count == 0 || h.signal_count > blob::kMaxIoSignals)
    return Status::Error(ErrorCode::kBadDimension, "I/O signal count", h.signal_count);
  // Records, then the name table: the section holds exactly these, nothing after them.
  const uint64_t records = sizeof(blob::IoHeader) +
                           uint64_t{h.message_count} * sizeof(blob::MessageRecord) +
                           uint64_t{h.signal_count} * sizeof(blob::SignalRecord);
  if (records + h.name_table_bytes != io.size)
    return Status::Error(ErrorCode::kSizeMismatch, "I/O section");
  b.message_count = h.message_count;
  b.signal_count = h.signal_count;
  b.messages = reinterpret_cast<const blob::MessageRecord*>(io.data + sizeof(blob::IoHeader));
  b.signals = reinterpret_cast<const blob::SignalRecord*>(
      io.data + sizeof(blob::IoHeader) + h.message_count * sizeof(blob::MessageRecord));
  const char* table = reinterpret_cast<const char*>(io.data + records);

  for (uint32_t i = 0; i < b.message_count; ++i) {
    FLIPNET_RETURN_IF_ERROR(check_message(b.messages[i], i));
    for (uint32_t j = 0; j < i; ++j) {
      if (b.messages[j].id == b.messages[i].id && b.messages[j].extended == b.messages[i].extended)
        return Status::Error(ErrorCode::kIoDuplicateMessage, "I/O message", i);
    }
  }
  for (uint32_t i = 0; i < b.signal_count; ++i) {
    FLIPNET_RETURN_IF_ERROR(check_signal(b.signals[i], i, b.message_count, b.messages));
  }
  FLIPNET_RETURN_IF_ERROR(check_grouping(b));
  FLIPNET_RETURN_IF_ERROR(check_model_indices(b, model));
  FLIPNET_RETURN_IF_ERROR(check_names(b, table, h.name_table_bytes));
  if (h.name_table_bytes > 0) b.names = table;
  *out = b;
  return Status::Ok();
}

}  // namespace flipnet::can

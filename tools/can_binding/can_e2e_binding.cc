#include "tools/can_binding/can_e2e_binding.h"

#include <cctype>

#include "tools/common/tool_error.h"
#include "tools/dbc/dbc_error.h"

namespace flipnet::tools {
namespace {

constexpr uint32_t kHeaderBytes = 3;  // Profile 05: CRC low, CRC high, counter

// VW-style "<Message>_CRC", "CRC", "Crc": the name ends in CRC, in any case.
bool names_a_crc(const std::string& name) {
  if (name.size() < 3) return false;
  std::string tail;
  for (size_t i = name.size() - 3; i < name.size(); ++i)
    tail += static_cast<char>(std::tolower(static_cast<unsigned char>(name[i])));
  return tail == "crc";
}

}  // namespace

uint32_t e2e_header_byte(const DbcDatabase& db, const DbcMessage& m) {
  const DbcSignal* crc = nullptr;
  for (const DbcSignal& s : m.signals) {
    if (!names_a_crc(s.name)) continue;
    if (crc != nullptr)
      throw ToolError(dbc_message(db.file, s.line,
                                  "message '" + m.name + "' has two CRC signals ('" + crc->name +
                                      "', '" + s.name + "'); the E2E header position is unclear"));
    if (s.length != 16 || s.byte_order != DbcByteOrder::kIntel || s.start_bit % 8 != 0)
      throw ToolError(dbc_message(db.file, s.line,
                                  "signal '" + m.name + "." + s.name +
                                      "' looks like a CRC but is not the 16-bit Intel, "
                                      "byte-aligned CRC of E2E Profile 05"));
    crc = &s;
  }
  return crc == nullptr ? 0 : crc->start_bit / 8;
}

void apply_e2e_flag(const DbcDatabase& db, const DbcMessage& m, const E2eFlag& flag,
                    const std::string& item, const std::vector<const BoundSignal*>& bound,
                    blob::MessageRecord* r) {
  const std::string what = "--e2e " + item + ": " + message_place(db, m);
  if (r->e2e_profile != 0) throw ToolError(what + " is given twice");
  if (m.length < kHeaderBytes)
    throw ToolError(what + " has " + std::to_string(m.length) +
                    " bytes; the E2E Profile 05 header alone needs 3");
  const uint32_t header = e2e_header_byte(db, m);
  if (header + kHeaderBytes > m.length)
    throw ToolError(what + ": its CRC signal puts the E2E header past the payload end");
  for (const BoundSignal* b : bound) {
    if (b->message != &m) continue;
    const auto bytes = signal_byte_span(*b->signal);
    if (bytes.first < header + kHeaderBytes && header <= bytes.second)
      throw ToolError(b->flag + ": " +
                      dbc_message(db.file, b->signal->line,
                                  "signal '" + m.name + "." + b->signal->name + "' (bytes " +
                                      std::to_string(bytes.first) + "-" +
                                      std::to_string(bytes.second) +
                                      ") overlaps the E2E header (bytes " + std::to_string(header) +
                                      "-" + std::to_string(header + kHeaderBytes - 1) + ")"));
  }
  r->e2e_profile = static_cast<uint8_t>(blob::E2eProfile::kProfile05);
  r->e2e.data_id = flag.data_id;
  r->e2e.data_length_bits = static_cast<uint16_t>(8 * m.length);  // the whole payload
  r->e2e.offset_bits = static_cast<uint16_t>(8 * header);
  r->e2e.max_delta_counter = flag.max_delta_counter;
}

}  // namespace flipnet::tools

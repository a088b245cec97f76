#include "tools/export/inspect_binding.h"

#include <cstdio>
#include <string>

#include "tools/export/number_format.h"

namespace flipnet::tools {
namespace {

// A name as "  Name", or nothing for a blob without names.
std::string name_field(const char* name) {
  return name[0] != '\0' ? std::string("  ") + name : std::string();
}

void describe_message(std::ostream& o, const can::IoBinding& b, uint32_t index) {
  const blob::MessageRecord& m = b.messages[index];
  char line[200];
  const bool receive = m.direction == static_cast<uint8_t>(blob::IoDirection::kReceive);
  std::snprintf(line, sizeof line, "  id 0x%X %s %s  %s  %u bytes  cycle %u ms",
                static_cast<unsigned>(m.id), m.extended ? "extended" : "standard",
                m.fd ? "CAN FD" : "CAN", receive ? "rx" : "tx", static_cast<unsigned>(m.length),
                static_cast<unsigned>(m.cycle_time_ms));
  o << "  message " << index << name_field(b.message_name(index)) << line;
  if (receive) o << "  timeout " << m.timeout_ms << " ms";
  if (m.e2e_profile == static_cast<uint8_t>(blob::E2eProfile::kProfile05)) {
    std::snprintf(line, sizeof line, "  E2E P05 DataID 0x%04X header byte %u max delta %u",
                  static_cast<unsigned>(m.e2e.data_id),
                  static_cast<unsigned>(m.e2e.offset_bits / 8),
                  static_cast<unsigned>(m.e2e.max_delta_counter));
    o << line;
  } else {
    o << "  no E2E";
  }
  o << "\n";
}

void describe_signal(std::ostream& o, const can::IoBinding& b, uint32_t index) {
  const blob::SignalRecord& s = b.signals[index];
  const bool receive = b.is_receive(s.message_index);
  const can::SignalLayout& l = s.layout;
  const char* type = l.value_type == 1 ? "float32" : l.value_type == 2 ? "float64" : "integer";
  char line[120];
  std::snprintf(line, sizeof line, "    %s[%u]", receive ? "obs" : "act",
                static_cast<unsigned>(s.model_index));
  o << line << name_field(b.signal_name(index));
  std::snprintf(line, sizeof line, "  %u|%u@%u%c %s", static_cast<unsigned>(l.start_bit),
                static_cast<unsigned>(l.length), static_cast<unsigned>(l.byte_order),
                l.is_signed ? '-' : '+', type);
  o << line << "  (" << format_number(l.factor) << "," << format_number(l.offset) << ") ["
    << format_number(l.minimum) << "|" << format_number(l.maximum) << "]\n";
}

}  // namespace

void describe_binding(std::ostream& o, const can::IoBinding& b) {
  o << "CAN binding (" << b.message_count << " messages, " << b.signal_count << " signals):\n";
  for (uint32_t m = 0; m < b.message_count; ++m) {
    describe_message(o, b, m);
    const blob::MessageRecord& r = b.messages[m];
    for (uint32_t i = r.first_signal; i < r.first_signal + r.signal_count; ++i)
      describe_signal(o, b, i);
  }
}

}  // namespace flipnet::tools

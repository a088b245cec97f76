#include "tools/can_binding/can_bound_signal.h"

#include "tools/common/tool_error.h"
#include "tools/dbc/dbc_error.h"
#include "tools/dbc/dbc_lookup.h"

namespace flipnet::tools {

std::vector<BoundSignal> resolve_bound_signals(const DbcDatabase& db,
                                               const std::vector<std::string>& names,
                                               const char* flag, uint32_t expected,
                                               const char* dim) {
  if (names.size() != expected)
    throw ToolError(std::string(flag) + " names " + std::to_string(names.size()) +
                    " signals but the model has " + dim + " " + std::to_string(expected) +
                    ": bind each one exactly once");
  std::vector<BoundSignal> out;
  for (uint32_t i = 0; i < names.size(); ++i) {
    const std::string item = std::string(flag) + " item " + std::to_string(i + 1);
    DbcSignalRef ref;
    try {
      ref = find_signal(db, names[i]);
    } catch (const ToolError& e) {
      throw ToolError(item + ": " + e.what());
    }
    const DbcSignal& s = *ref.signal;
    if (s.mux_role != DbcMuxRole::kNone || !s.mux_switch.empty())
      throw ToolError(item + ": " +
                      dbc_message(db.file, s.line,
                                  "signal '" + ref.message->name + "." + s.name +
                                      "' is multiplexed (or a multiplexer switch); the binding "
                                      "cannot follow a switch value"));
    for (const BoundSignal& b : out) {
      if (b.signal == ref.signal)
        throw ToolError(item + ": signal '" + ref.message->name + "." + s.name +
                        "' is already bound by " + b.flag);
    }
    out.push_back({ref.message, ref.signal, i, item + " '" + names[i] + "'"});
  }
  return out;
}

can::SignalLayout runtime_layout(const DbcSignal& s) {
  can::SignalLayout l{};
  l.factor = s.factor;
  l.offset = s.offset;
  l.minimum = s.minimum;
  l.maximum = s.maximum;
  l.start_bit = static_cast<uint16_t>(s.start_bit);
  l.length = static_cast<uint8_t>(s.length);
  l.byte_order = static_cast<uint8_t>(
      s.byte_order == DbcByteOrder::kIntel ? can::ByteOrder::kIntel : can::ByteOrder::kMotorola);
  l.is_signed = s.is_signed ? 1 : 0;
  l.value_type =
      static_cast<uint8_t>(s.value_type == DbcValueType::kFloat32   ? can::ValueType::kFloat32
                           : s.value_type == DbcValueType::kFloat64 ? can::ValueType::kFloat64
                                                                    : can::ValueType::kInteger);
  return l;
}

std::pair<uint32_t, uint32_t> signal_byte_span(const DbcSignal& s) {
  const uint32_t first =
      s.byte_order == DbcByteOrder::kIntel ? s.start_bit : can::motorola_msb_position(s.start_bit);
  return {first / 8, (first + s.length - 1) / 8};
}

std::string message_place(const DbcDatabase& db, const DbcMessage& m) {
  return "message '" + m.name + "' (" + db.file + ":" + std::to_string(m.line) + ")";
}

}  // namespace flipnet::tools

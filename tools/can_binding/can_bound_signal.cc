#include "tools/can_binding/can_bound_signal.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "tools/common/tool_error.h"
#include "tools/dbc/dbc_error.h"
#include "tools/dbc/dbc_listing.h"
#include "tools/dbc/dbc_lookup.h"

namespace flipnet::tools {
namespace {

constexpr const char* kFloat32Range =
    "float32's range -3.4028235e+38 to 3.4028235e+38 (the model's inputs and outputs are float32)";

// "raw values 0..255", "raw values -128..127": what decoded_span spans.
std::string raw_values(const DbcSignal& s) {
  if (s.value_type != DbcValueType::kInteger) return "raw values -1..1";
  const uint32_t n = s.length;
  if (s.is_signed)
    return "raw values -" + std::to_string(uint64_t{1} << (n - 1)) + ".." +
           std::to_string((uint64_t{1} << (n - 1)) - 1);
  return "raw values 0.." + std::to_string(n == 64 ? UINT64_MAX : (uint64_t{1} << n) - 1);
}

// The float32 rule of validate_signal_layout (docs/can-codec.md), with the numbers a user needs
// to fix the DBC: the runtime's own check would only say "scaling beyond float32".
void check_float32_range(const DbcDatabase& db, const DbcMessage& m, const DbcSignal& s,
                         const std::string& item) {
  const can::SignalLayout layout = runtime_layout(s);
  if (!std::isfinite(s.factor) || s.factor == 0.0 || !std::isfinite(s.offset)) return;
  const std::string name = "signal '" + m.name + "." + s.name + "'";
  const auto inside = [](double v) { return v >= -can::kFloat32Max && v <= can::kFloat32Max; };
  if (can::has_range(layout) && !(inside(s.minimum) && inside(s.maximum)))
    throw ToolError(item + ": " +
                    dbc_message(db.file, s.line,
                                name + " has the range [" + format_dbc_number(s.minimum) + "|" +
                                    format_dbc_number(s.maximum) + "], beyond " + kFloat32Range));
  const can::PhysicalSpan span = can::decoded_span(layout);
  if (!(inside(span.low) && inside(span.high)))
    throw ToolError(item + ": " +
                    dbc_message(db.file, s.line,
                                name + " (factor " + format_dbc_number(s.factor) + ", offset " +
                                    format_dbc_number(s.offset) + ") decodes its " + raw_values(s) +
                                    " to " + format_dbc_number(span.low) + ".." +
                                    format_dbc_number(span.high) + ", beyond " + kFloat32Range));
}

}  // namespace

std::vector<BoundSignal> resolve_bound_signals(const DbcDatabase& db,
                                               const std::vector<std::string>& names,
                                               const char* flag, uint32_t expected,
                                               const char* dim) {
  if (names.size() != expected)
    throw ToolError(std::string(flag) + " names " + std::to_string(names.size()) +
                    " signals but the model has " + dim + " " + std::to_string(expected) +
                    ": bind each one exactly once");
  std::vector<BoundSignal> out;
  std::unordered_map<const DbcSignal*, size_t> bound;  // into `out`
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
    const auto twice = bound.find(ref.signal);
    if (twice != bound.end())
      throw ToolError(item + ": signal '" + ref.message->name + "." + s.name +
                      "' is already bound by " + out[twice->second].flag);
    check_float32_range(db, *ref.message, s, item);
    bound.emplace(ref.signal, out.size());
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

#include "tools/dbc/dbc_listing.h"

#include <algorithm>
#include <charconv>
#include <vector>

#include "tools/dbc/dbc_error.h"
#include "tools/dbc/dbc_signal_layout.h"

namespace flipnet::tools {
namespace {

using Row = std::vector<std::string>;

// Left-aligned columns two spaces apart, each as wide as its widest cell.
std::string format_table(const std::vector<Row>& rows, const std::string& indent) {
  std::vector<size_t> width;
  for (const Row& row : rows) {
    if (width.size() < row.size()) width.resize(row.size(), 0);
    for (size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  std::string text;
  for (const Row& row : rows) {
    std::string line = indent;
    for (size_t i = 0; i < row.size(); ++i) {
      line += row[i];
      if (i + 1 < row.size()) line += std::string(width[i] - row[i].size() + 2, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    text += line + "\n";
  }
  return text;
}

std::string layout(const DbcSignal& signal) {
  return std::to_string(signal.start_bit) + "|" + std::to_string(signal.length) + "@" +
         (signal.byte_order == DbcByteOrder::kIntel ? "1" : "0") + (signal.is_signed ? "-" : "+");
}

std::string type(const DbcSignal& signal) {
  switch (signal.value_type) {
    case DbcValueType::kFloat32:
      return "float32";
    case DbcValueType::kFloat64:
      return "float64";
    case DbcValueType::kInteger:
      break;
  }
  return (signal.is_signed ? "int" : "uint") + std::to_string(signal.length);
}

std::string mux(const DbcSignal& signal) {
  std::string text;
  switch (signal.mux_role) {
    case DbcMuxRole::kNone:
      break;
    case DbcMuxRole::kSwitch:
      text = "M";
      break;
    case DbcMuxRole::kMultiplexed:
      text = "m" + std::to_string(signal.mux_value);
      break;
    case DbcMuxRole::kMultiplexedSwitch:
      text = "m" + std::to_string(signal.mux_value) + "M";
      break;
  }
  if (!signal.mux_switch.empty()) {
    text += " if " + signal.mux_switch + " in ";
    for (size_t i = 0; i < signal.mux_ranges.size(); ++i) {
      const DbcMuxRange& range = signal.mux_ranges[i];
      text += (i > 0 ? "," : "") + std::to_string(range.low);
      if (range.high != range.low) text += "-" + std::to_string(range.high);
    }
  }
  return text;
}

std::string receivers(const DbcSignal& signal) {
  std::string text;
  for (const std::string& node : signal.receivers) text += (text.empty() ? "" : ",") + node;
  return text;
}

// "// " before every line of a comment, which may span several.
std::string comment_lines(std::string comment, const std::string& indent) {
  while (!comment.empty() && (comment.back() == '\n' || comment.back() == ' ')) comment.pop_back();
  std::string text = indent + "// ";
  for (const char c : comment) text += c == '\n' ? "\n" + indent + "// " : std::string(1, c);
  return text + "\n";
}

std::string signal_table(const DbcMessage& message) {
  std::vector<Row> rows = {{"signal", "layout", "msb..lsb", "type", "factor", "offset", "min",
                            "max", "unit", "mux", "receivers"}};
  for (const DbcSignal& signal : message.signals) {
    const std::string bits = signal.defect.empty()
                                 ? std::to_string(dbc_signal_msb_bit(signal)) + ".." +
                                       std::to_string(dbc_signal_lsb_bit(signal))
                                 : "OUTSIDE";
    rows.push_back({signal.name, layout(signal), bits, type(signal),
                    format_dbc_number(signal.factor), format_dbc_number(signal.offset),
                    format_dbc_number(signal.minimum), format_dbc_number(signal.maximum),
                    signal.unit.empty() ? "-" : signal.unit, mux(signal), receivers(signal)});
  }
  return format_table(rows, "    ");
}

std::string message_header(const DbcMessage& message) {
  std::string text =
      format_dbc_id(message) + "  " + message.name + "  " + std::to_string(message.length) +
      " bytes  " + (message.fd ? "CAN FD" : "CAN") + "  " +
      (message.cycle_time_ms == 0 ? "no cycle"
                                  : "every " + std::to_string(message.cycle_time_ms) + " ms") +
      "  from " + (message.transmitter.empty() ? "-" : message.transmitter);
  return text + "\n";
}

}  // namespace

std::string format_dbc_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string format_dbc_id(const DbcMessage& message) {
  std::string text = dbc_hex(message.id);
  if (message.extended) text += " ext";
  if (message.pseudo_id) text += " pseudo";
  return text;
}

std::string format_dbc_listing(const DbcDatabase& db) {
  size_t signals = 0;
  for (const DbcMessage& message : db.messages) signals += message.signals.size();
  std::string text = db.file + ": " + std::to_string(db.messages.size()) + " messages, " +
                     std::to_string(signals) + " signals, " + std::to_string(db.nodes.size()) +
                     " nodes\n";
  for (const DbcMessage& message : db.messages)
    text += "\n" + message_header(message) + signal_table(message);
  return text;
}

std::string format_dbc_message(const DbcMessage& message) {
  std::string text = message_header(message);
  if (!message.comment.empty()) text += comment_lines(message.comment, "  ");
  text += signal_table(message);
  for (const DbcSignal& signal : message.signals) {
    const bool has_details = !signal.comment.empty() || signal.start_value_raw ||
                             !signal.value_descriptions.empty() || !signal.defect.empty();
    if (!has_details) continue;
    text += "\n  " + signal.name + " (line " + std::to_string(signal.line) + ")\n";
    if (!signal.defect.empty()) text += "    defect: " + signal.defect + "\n";
    if (!signal.comment.empty()) text += comment_lines(signal.comment, "    ");
    if (signal.start_value_raw)
      text += "    start value (raw): " + format_dbc_number(*signal.start_value_raw) + "\n";
    for (const auto& [value, description] : signal.value_descriptions)
      text += "    " + std::to_string(value) + " = " + description + "\n";
  }
  return text;
}

}  // namespace flipnet::tools

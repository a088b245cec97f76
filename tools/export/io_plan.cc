#include "tools/export/io_plan.h"

#include <cstring>

#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

// Appends `name` and its NUL to the table; returns its offset. The DBC reader only yields
// [A-Za-z0-9_]+ names, and the runtime check after export re-validates the table.
uint32_t add_name(std::vector<uint8_t>* table, const std::string& name) {
  const auto offset = static_cast<uint32_t>(table->size());
  table->insert(table->end(), name.begin(), name.end());
  table->push_back(0);
  return offset;
}

}  // namespace

std::vector<uint8_t> io_section_bytes(const IoPlan& plan) {
  blob::IoHeader header = plan.header;
  std::vector<blob::MessageRecord> messages = plan.messages;
  std::vector<blob::SignalRecord> signals = plan.signals;
  std::vector<uint8_t> table;
  const bool named = !plan.message_names.empty() || !plan.signal_names.empty();
  if (named) {
    if (plan.message_names.size() != messages.size() || plan.signal_names.size() != signals.size())
      throw ToolError("internal error: the CAN binding has names for only some of its records");
    table.push_back(0);  // offset 0 is "no name" (docs/blob-format.md)
    for (size_t i = 0; i < messages.size(); ++i)
      messages[i].name_offset = add_name(&table, plan.message_names[i]);
    for (size_t i = 0; i < signals.size(); ++i)
      signals[i].name_offset = add_name(&table, plan.signal_names[i]);
  } else {
    for (blob::MessageRecord& m : messages) m.name_offset = 0;
    for (blob::SignalRecord& s : signals) s.name_offset = 0;
  }
  header.name_table_bytes = static_cast<uint32_t>(table.size());

  const size_t message_bytes = messages.size() * sizeof(blob::MessageRecord);
  const size_t signal_bytes = signals.size() * sizeof(blob::SignalRecord);
  std::vector<uint8_t> out(sizeof header + message_bytes + signal_bytes + table.size(), 0);
  uint8_t* at = out.data();
  std::memcpy(at, &header, sizeof header);
  at += sizeof header;
  if (message_bytes > 0) std::memcpy(at, messages.data(), message_bytes);
  at += message_bytes;
  if (signal_bytes > 0) std::memcpy(at, signals.data(), signal_bytes);
  at += signal_bytes;
  if (!table.empty()) std::memcpy(at, table.data(), table.size());
  return out;
}

}  // namespace flipnet::tools

#include "tools/dbc/dbc_lookup.h"

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "tools/common/printable_text.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// Same name but for letter case: what a user who mistyped probably meant.
bool same_ignoring_case(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c + 32) : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

std::string did_you_mean(const std::vector<std::string>& candidates) {
  return candidates.empty() ? "" : " (did you mean " + joined(candidates) + "?)";
}

const DbcMessage* message_named(const DbcDatabase& db, const std::string& name) {
  for (const DbcMessage& message : db.messages)
    if (message.name == name) return &message;
  return nullptr;
}

DbcSignalRef checked(const DbcMessage& message, const DbcSignal& signal) {
  if (!signal.defect.empty()) throw ToolError(signal.defect);
  return {&message, &signal};
}

}  // namespace

DbcSignalRef find_signal(const DbcDatabase& db, const std::string& name) {
  const size_t dot = name.find('.');
  if (dot != std::string::npos) {
    const std::string message_name = name.substr(0, dot);
    const std::string signal_name = name.substr(dot + 1);
    const DbcMessage* message = message_named(db, message_name);
    if (message == nullptr) {
      std::vector<std::string> close;
      for (const DbcMessage& m : db.messages)
        if (same_ignoring_case(m.name, message_name)) close.push_back(m.name);
      throw ToolError(db.file + ": no message '" + printable(message_name) + "'" +
                      did_you_mean(close));
    }
    std::vector<std::string> close;
    for (const DbcSignal& signal : message->signals) {
      if (signal.name == signal_name) return checked(*message, signal);
      if (same_ignoring_case(signal.name, signal_name))
        close.push_back(message->name + "." + signal.name);
    }
    throw ToolError(db.file + ": message '" + message->name + "' has no signal '" +
                    printable(signal_name) + "'" + did_you_mean(close));
  }

  std::vector<DbcSignalRef> found;
  std::vector<std::string> close;
  for (const DbcMessage& message : db.messages) {
    for (const DbcSignal& signal : message.signals) {
      if (signal.name == name)
        found.push_back({&message, &signal});
      else if (same_ignoring_case(signal.name, name))
        close.push_back(message.name + "." + signal.name);
    }
  }
  if (found.empty())
    throw ToolError(db.file + ": no signal '" + printable(name) + "' in any message" +
                    did_you_mean(close));
  if (found.size() > 1) {
    std::vector<std::string> candidates;
    for (const DbcSignalRef& ref : found) candidates.push_back(ref.message->name + "." + name);
    throw ToolError(db.file + ": signal '" + name + "' is in " + std::to_string(found.size()) +
                    " messages; name one of " + joined(candidates));
  }
  return checked(*found[0].message, *found[0].signal);
}

const DbcMessage& find_message(const DbcDatabase& db, const std::string& name_or_id) {
  if (const DbcMessage* message = message_named(db, name_or_id)) return *message;
  // An id: decimal, or hex with 0x. strtoull would also take "-1" and " 12": digits only.
  const bool is_hex = name_or_id.size() > 2 &&
                      (name_or_id.compare(0, 2, "0x") == 0 || name_or_id.compare(0, 2, "0X") == 0);
  const std::string digits = is_hex ? name_or_id.substr(2) : name_or_id;
  const char* const allowed = is_hex ? "0123456789abcdefABCDEF" : "0123456789";
  if (!digits.empty() && digits.size() <= 10 &&
      digits.find_first_not_of(allowed) == std::string::npos) {
    const uint64_t id = std::strtoull(digits.c_str(), nullptr, is_hex ? 16 : 10);
    std::vector<const DbcMessage*> found;
    for (const DbcMessage& message : db.messages)
      if (message.id == id) found.push_back(&message);
    if (found.size() == 1) return *found[0];
    if (found.size() > 1) {
      std::vector<std::string> names;
      for (const DbcMessage* message : found) names.push_back(message->name);
      throw ToolError(db.file + ": id " + name_or_id + " is used by " + joined(names) +
                      " (standard and extended); name the message");
    }
  }
  throw ToolError(db.file + ": no message named or with id '" + printable(name_or_id) + "'");
}

}  // namespace flipnet::tools

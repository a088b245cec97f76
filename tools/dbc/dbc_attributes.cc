// Applies the three attributes the exporter needs, each with its BA_DEF_DEF_ default:
//   GenMsgCycleTime  (BO_) the period in ms, 0 = none;
//   VFrameFormat     (BO_) CAN FD when the value's name ends in "CAN_FD" (StandardCAN_FD,
//                          ExtendedCAN_FD) or, if not an ENUM, when it is 14 or 15;
//   GenSigStartValue (SG_) the raw value before the first frame.
// A value of the wrong kind for these is an error at its line; other attributes are only parsed.
#include <cmath>
#include <cstdint>
#include <string>

#include "tools/dbc/dbc_error.h"
#include "tools/dbc/dbc_numbers.h"
#include "tools/dbc/dbc_parse_state.h"

namespace flipnet::tools {
namespace {

constexpr const char* kCycleTime = "GenMsgCycleTime";
constexpr const char* kFrameFormat = "VFrameFormat";
constexpr const char* kStartValue = "GenSigStartValue";

const char* object_words(DbcObjectKind kind) {
  switch (kind) {
    case DbcObjectKind::kDatabase:
      return "the database";
    case DbcObjectKind::kNode:
      return "nodes (BU_)";
    case DbcObjectKind::kMessage:
      return "messages (BO_)";
    case DbcObjectKind::kSignal:
      return "signals (SG_)";
    case DbcObjectKind::kEnvironmentVariable:
      return "environment variables (EV_)";
  }
  return "";
}

class AttributeResolver {
 public:
  explicit AttributeResolver(DbcParseState& state) : state_(state) {}

  void run() {
    check_definition(kCycleTime, DbcObjectKind::kMessage, false);
    check_definition(kFrameFormat, DbcObjectKind::kMessage, true);
    check_definition(kStartValue, DbcObjectKind::kSignal, false);
    for (const auto& [name, value] : state_.attribute_defaults)
      if (state_.attribute_definitions.count(name) == 0)
        state_.warn(value.line,
                    "BA_DEF_DEF_ for attribute '" + name + "', which no BA_DEF_ defines");

    const uint32_t cycle_default = with_default(kCycleTime, 0u, &AttributeResolver::cycle_time);
    const bool fd_default = with_default(kFrameFormat, false, &AttributeResolver::is_fd);
    std::optional<double> start_default;
    if (const DbcAttributeValue* value = find_default(kStartValue))
      start_default = number(*value, kStartValue);
    for (DbcMessage& message : state_.db.messages) {
      message.cycle_time_ms = cycle_default;
      message.fd = fd_default;
      for (DbcSignal& signal : message.signals) signal.start_value_raw = start_default;
    }

    for (const DbcAttributeAssignment& assignment : state_.attribute_assignments) {
      if (state_.attribute_definitions.count(assignment.name) == 0)
        state_.warn(assignment.value.line, "BA_ for attribute '" + assignment.name +
                                               "', which no BA_DEF_ defines; read as written");
      DbcMessage& message = state_.db.messages[assignment.message];
      if (assignment.name == kCycleTime) {
        require_object(assignment, DbcObjectKind::kMessage);
        message.cycle_time_ms = cycle_time(assignment.value);
      } else if (assignment.name == kFrameFormat) {
        require_object(assignment, DbcObjectKind::kMessage);
        message.fd = is_fd(assignment.value);
      } else if (assignment.name == kStartValue) {
        require_object(assignment, DbcObjectKind::kSignal);
        message.signals[assignment.signal].start_value_raw = number(assignment.value, kStartValue);
      }
    }
  }

 private:
  const DbcAttributeDefinition* definition(const std::string& name) const {
    const auto it = state_.attribute_definitions.find(name);
    return it == state_.attribute_definitions.end() ? nullptr : &it->second;
  }

  const DbcAttributeValue* find_default(const std::string& name) const {
    const auto it = state_.attribute_defaults.find(name);
    return it == state_.attribute_defaults.end() ? nullptr : &it->second;
  }

  template <typename T>
  T with_default(const char* name, T none,
                 T (AttributeResolver::*convert)(const DbcAttributeValue&)) {
    const DbcAttributeValue* value = find_default(name);
    return value == nullptr ? none : (this->*convert)(*value);
  }

  [[noreturn]] void fail(const DbcAttributeValue& value, const std::string& what) const {
    throw_dbc_error(state_.db.file, value.line, what,
                    value.is_string ? "\"" + value.text + "\"" : value.text);
  }

  // The definition must be for the object the reader applies the attribute to, and of a type
  // whose values it can read (numbers; VFrameFormat also ENUM or STRING).
  void check_definition(const char* name, DbcObjectKind object, bool names_allowed) const {
    const DbcAttributeDefinition* found = definition(name);
    if (found == nullptr) return;
    if (found->object != object)
      throw_dbc_error(state_.db.file, found->line,
                      std::string("attribute '") + name + "' is defined for " +
                          object_words(found->object) + "; it applies to " + object_words(object));
    const bool is_name =
        found->type == DbcAttributeType::kString || found->type == DbcAttributeType::kEnum;
    if (is_name && !names_allowed)
      throw_dbc_error(state_.db.file, found->line,
                      std::string("attribute '") + name + "' must be INT, HEX or FLOAT");
  }

  void require_object(const DbcAttributeAssignment& assignment, DbcObjectKind object) const {
    if (assignment.object != object)
      fail(assignment.value, "attribute '" + assignment.name + "' applies to " +
                                 object_words(object) + ", not to " +
                                 object_words(assignment.object));
  }

  double number(const DbcAttributeValue& value, const std::string& name) const {
    const auto parsed = value.is_string ? std::nullopt : parse_dbc_number(value.text);
    if (!parsed) fail(value, "attribute '" + name + "' needs a number");
    return *parsed;
  }

  uint32_t cycle_time(const DbcAttributeValue& value) {
    const double ms = number(value, kCycleTime);
    if (ms < 0 || ms > UINT32_MAX || std::floor(ms) != ms)
      fail(value, std::string(kCycleTime) + " must be a whole number of milliseconds, 0 or more");
    return static_cast<uint32_t>(ms);
  }

  bool is_fd(const DbcAttributeValue& value) {
    std::string name = value.text;
    if (!value.is_string) {
      const double number_value = number(value, kFrameFormat);
      const DbcAttributeDefinition* found = definition(kFrameFormat);
      if (found == nullptr || found->type != DbcAttributeType::kEnum)
        return number_value == 14 || number_value == 15;  // StandardCAN_FD, ExtendedCAN_FD
      const size_t count = found->enum_names.size();
      if (number_value < 0 || std::floor(number_value) != number_value ||
          number_value >= static_cast<double>(count))
        fail(value, std::string(kFrameFormat) + " is not an index of its ENUM of " +
                        std::to_string(count) + " names (line " + std::to_string(found->line) +
                        ")");
      name = found->enum_names[static_cast<size_t>(number_value)];
    }
    const std::string suffix = "CAN_FD";
    return name.size() >= suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  }

  DbcParseState& state_;
};

}  // namespace

void apply_attributes(DbcParseState& state) {
  AttributeResolver(state).run();
}

}  // namespace flipnet::tools

// DBC attributes: their statements read (BA_DEF_, BA_DEF_DEF_, BA_), then, once the whole file
// is read, the three the exporter needs applied.

#include <cmath>
#include <cstdint>
#include <string>

#include "tools/dbc/dbc_error.h"
#include "tools/dbc/dbc_numbers.h"
#include "tools/dbc/dbc_parse_state.h"

namespace flipnet::tools {

// BA_DEF_, BA_DEF_DEF_ and BA_: attribute definitions, defaults and values. Every statement is
// read in full (so a malformed one is an error at its line), but only message and signal values
// are kept: the three attributes the reader applies (below) live there.
namespace {

DbcObjectKind parse_object_kind(DbcCursor& cursor) {
  if (cursor.accept_word("BU_")) return DbcObjectKind::kNode;
  if (cursor.accept_word("BO_")) return DbcObjectKind::kMessage;
  if (cursor.accept_word("SG_")) return DbcObjectKind::kSignal;
  if (cursor.accept_word("EV_")) return DbcObjectKind::kEnvironmentVariable;
  return DbcObjectKind::kDatabase;
}

DbcAttributeValue parse_value(DbcCursor& cursor) {
  DbcAttributeValue value;
  value.line = cursor.peek().line;
  value.is_string = cursor.peek().kind == DbcTokenKind::kString;
  value.text = value.is_string ? cursor.next().text
                               : cursor.expect_word("the attribute value (a number or a string)");
  return value;
}

}  // namespace

void parse_attribute_definition(DbcParseState& state) {
  DbcCursor& cursor = state.cursor;
  const DbcToken keyword = cursor.next();
  DbcAttributeDefinition definition;
  definition.line = keyword.line;
  definition.object = parse_object_kind(cursor);
  const std::string name = cursor.expect_string("the attribute name");
  const DbcToken type_token = cursor.peek();
  const std::string type = cursor.expect_word("the attribute type INT, HEX, FLOAT, STRING or ENUM");
  if (type == "INT" || type == "HEX" || type == "FLOAT") {
    definition.type = type == "INT"   ? DbcAttributeType::kInt
                      : type == "HEX" ? DbcAttributeType::kHex
                                      : DbcAttributeType::kFloat;
    cursor.expect_number("the attribute's minimum");
    cursor.expect_number("the attribute's maximum");
  } else if (type == "STRING") {
    definition.type = DbcAttributeType::kString;
  } else if (type == "ENUM") {
    definition.type = DbcAttributeType::kEnum;
    while (cursor.peek().kind == DbcTokenKind::kString) {
      state.count_entries(1, cursor.peek().line);
      definition.enum_names.push_back(cursor.next().text);
      if (!cursor.accept_punctuation(',')) break;
    }
  } else {
    cursor.fail_at(type_token, "unknown attribute type; expected INT, HEX, FLOAT, STRING or ENUM");
  }
  cursor.end_statement("BA_DEF_ \"" + name + "\"", state.db.warnings);
  if (state.attribute_definitions.count(name) != 0)
    state.warn(definition.line, "attribute '" + name + "' is defined again; the last wins");
  else
    state.count_entries(1, definition.line);
  state.attribute_definitions[name] = definition;
}

void parse_attribute_default(DbcParseState& state) {
  DbcCursor& cursor = state.cursor;
  cursor.next();
  const std::string name = cursor.expect_string("the attribute name");
  const DbcAttributeValue value = parse_value(cursor);
  cursor.end_statement("BA_DEF_DEF_ \"" + name + "\"", state.db.warnings);
  if (state.attribute_defaults.count(name) == 0) state.count_entries(1, value.line);
  state.attribute_defaults[name] = value;
}

void parse_attribute_value(DbcParseState& state) {
  DbcCursor& cursor = state.cursor;
  const DbcToken keyword = cursor.next();
  DbcAttributeAssignment assignment;
  assignment.name = cursor.expect_string("the attribute name");
  assignment.object = parse_object_kind(cursor);
  uint64_t dbc_id = 0;
  std::string signal_name;
  if (assignment.object == DbcObjectKind::kNode) {
    cursor.expect_name("the node name");
  } else if (assignment.object == DbcObjectKind::kEnvironmentVariable) {
    cursor.expect_name("the environment variable name");
  } else if (assignment.object != DbcObjectKind::kDatabase) {
    dbc_id = cursor.expect_unsigned("the message id", UINT32_MAX);
    if (assignment.object == DbcObjectKind::kSignal)
      signal_name = cursor.expect_name("the signal name");
  }
  assignment.value = parse_value(cursor);
  cursor.end_statement("BA_ \"" + assignment.name + "\"", state.db.warnings);

  const std::string statement = "BA_ \"" + assignment.name + "\"";
  if (assignment.object == DbcObjectKind::kMessage) {
    if (state.message_for(dbc_id, keyword.line, statement) == nullptr) return;
    assignment.message = state.message_by_dbc_id.at(dbc_id);
  } else if (assignment.object == DbcObjectKind::kSignal) {
    const DbcSignal* signal = state.signal_for(dbc_id, signal_name, keyword.line, statement);
    if (signal == nullptr) return;
    assignment.message = state.message_by_dbc_id.at(dbc_id);
    const DbcMessage& message = state.db.messages[assignment.message];
    assignment.signal = static_cast<size_t>(signal - message.signals.data());
  } else {
    return;  // database, node and environment attributes: none is applied
  }
  state.count_entries(1, keyword.line);
  state.attribute_assignments.push_back(std::move(assignment));
}

// Applies the three attributes the exporter needs, each with its BA_DEF_DEF_ default:
//   GenMsgCycleTime  (BO_) the period in ms, 0 = none;
//   VFrameFormat     (BO_) CAN FD when the value's name ends in "CAN_FD" (StandardCAN_FD,
//                          ExtendedCAN_FD) or, if not an ENUM, when it is 14 or 15;
//   GenSigStartValue (SG_) the raw value before the first frame.
// A value of the wrong kind for these is an error at its line; other attributes are only parsed.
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

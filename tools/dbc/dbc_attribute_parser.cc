// BA_DEF_, BA_DEF_DEF_ and BA_: attribute definitions, defaults and values. Every statement is
// read in full (so a malformed one is an error at its line), but only message and signal values
// are kept: the three attributes the reader applies (dbc_attributes.cc) live there.
#include "tools/dbc/dbc_parse_state.h"

namespace flipnet::tools {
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
      definition.enum_names.push_back(cursor.next().text);
      if (!cursor.accept_punctuation(',')) break;
    }
  } else {
    cursor.fail_at(type_token, "unknown attribute type; expected INT, HEX, FLOAT, STRING or ENUM");
  }
  cursor.end_statement("BA_DEF_ \"" + name + "\"", state.db.warnings);
  if (state.attribute_definitions.count(name) != 0)
    state.warn(definition.line, "attribute '" + name + "' is defined again; the last wins");
  state.attribute_definitions[name] = definition;
}

void parse_attribute_default(DbcParseState& state) {
  DbcCursor& cursor = state.cursor;
  cursor.next();
  const std::string name = cursor.expect_string("the attribute name");
  const DbcAttributeValue value = parse_value(cursor);
  cursor.end_statement("BA_DEF_DEF_ \"" + name + "\"", state.db.warnings);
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
  state.attribute_assignments.push_back(std::move(assignment));
}

}  // namespace flipnet::tools

// VAL_TABLE_ and VAL_: value descriptions ("0 = Off, 1 = On") of signals and shared tables.
#include "tools/dbc/dbc_parse_state.h"

namespace flipnet::tools {
namespace {

// "<int> "<text>"" pairs up to the end of the statement; a repeated value keeps the last text.
std::map<int64_t, std::string> parse_entries(DbcCursor& cursor) {
  std::map<int64_t, std::string> entries;
  while (!cursor.at_statement_end()) {
    const int64_t value = cursor.expect_integer("a value");
    entries[value] = cursor.expect_string("the description of value " + std::to_string(value));
  }
  return entries;
}

}  // namespace

void parse_value_table(DbcParseState& state) {
  DbcCursor& cursor = state.cursor;
  const DbcToken keyword = cursor.next();
  DbcValueTable table;
  table.name = cursor.expect_name("the value table name");
  table.entries = parse_entries(cursor);
  cursor.end_statement("VAL_TABLE_ " + table.name, state.db.warnings);
  for (DbcValueTable& other : state.db.value_tables) {
    if (other.name == table.name) {
      state.warn(keyword.line, "value table '" + table.name + "' is defined again; the last wins");
      other = std::move(table);
      return;
    }
  }
  state.db.value_tables.push_back(std::move(table));
}

void parse_value_descriptions(DbcParseState& state) {
  DbcCursor& cursor = state.cursor;
  const DbcToken keyword = cursor.next();
  // "VAL_ <id> <signal> ..." describes a signal; "VAL_ <variable> ..." an environment variable,
  // which the reader does not keep.
  const bool for_signal = cursor.peek().kind == DbcTokenKind::kWord &&
                          cursor.peek().text.find_first_not_of("0123456789") == std::string::npos;
  if (!for_signal) {
    const std::string variable = cursor.expect_name("the message id or environment variable");
    parse_entries(cursor);
    cursor.end_statement("VAL_ " + variable, state.db.warnings);
    return;
  }
  const uint64_t dbc_id = cursor.expect_unsigned("the message id", UINT32_MAX);
  const std::string name = cursor.expect_name("the signal name");
  auto entries = parse_entries(cursor);
  cursor.end_statement("VAL_ " + std::to_string(dbc_id) + " " + name, state.db.warnings);
  if (DbcSignal* signal = state.signal_for(dbc_id, name, keyword.line, "VAL_"))
    signal->value_descriptions = std::move(entries);
}

}  // namespace flipnet::tools

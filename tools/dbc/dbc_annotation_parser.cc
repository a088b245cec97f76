// The statements that add to a message or a signal defined earlier: CM_, VAL_TABLE_ and VAL_,
// SIG_VALTYPE_ and SG_MUL_VAL_. Each parser starts at its keyword and consumes the statement.

#include "tools/dbc/dbc_error.h"
#include "tools/dbc/dbc_numbers.h"
#include "tools/dbc/dbc_parse_state.h"

namespace flipnet::tools {

// CM_: comments on the database, a node, a message or a signal.
void parse_comment(DbcParseState& state) {
  DbcCursor& cursor = state.cursor;
  const DbcToken keyword = cursor.next();
  const int line = keyword.line;
  if (cursor.peek().kind == DbcTokenKind::kString) {
    state.db.comment = cursor.next().text;
  } else if (cursor.accept_word("BU_")) {
    const std::string node = cursor.expect_name("the node name");
    const std::string text = cursor.expect_string("the comment");
    const auto found = state.node_by_name.find(node);
    if (found != state.node_by_name.end())
      state.db.nodes[found->second].comment = text;
    else
      state.warn(line, "CM_ for node '" + node + "', which BU_ does not list; ignored");
  } else if (cursor.accept_word("BO_")) {
    const uint64_t dbc_id = cursor.expect_unsigned("the message id", UINT32_MAX);
    const std::string text = cursor.expect_string("the comment");
    if (DbcMessage* message = state.message_for(dbc_id, line, "CM_")) message->comment = text;
  } else if (cursor.accept_word("SG_")) {
    const uint64_t dbc_id = cursor.expect_unsigned("the message id", UINT32_MAX);
    const std::string name = cursor.expect_name("the signal name");
    const std::string text = cursor.expect_string("the comment");
    if (DbcSignal* signal = state.signal_for(dbc_id, name, line, "CM_")) signal->comment = text;
  } else if (cursor.accept_word("EV_")) {
    cursor.expect_name("the environment variable name");
    cursor.expect_string("the comment");
  } else {
    cursor.fail("expected the comment in double quotes or BU_, BO_, SG_ or EV_ after CM_");
  }
  cursor.end_statement("the comment", state.db.warnings);
}

// VAL_TABLE_ and VAL_: value descriptions ("0 = Off, 1 = On") of signals and shared tables.
namespace {

// The longest value table of the production fixtures has 73 entries (vw_mqb.dbc); tables of
// diagnostic trouble codes run to a few thousand. 65,536 is every value of a 16-bit signal.
constexpr size_t kMaxDbcValueEntries = 65536;

// "<int> "<text>"" pairs up to the end of the statement; a repeated value keeps the last text.
// `statement` names it in the refusal.
std::map<int64_t, std::string> parse_entries(DbcParseState& state, const std::string& statement) {
  DbcCursor& cursor = state.cursor;
  std::map<int64_t, std::string> entries;
  size_t read = 0;
  while (!cursor.at_statement_end()) {
    const int line = cursor.peek().line;
    if (++read > kMaxDbcValueEntries)
      throw_dbc_limit(state.db.file, line, "value descriptions in " + statement, read,
                      kMaxDbcValueEntries);
    state.count_entries(1, line);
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
  table.entries = parse_entries(state, "VAL_TABLE_ " + table.name);
  cursor.end_statement("VAL_TABLE_ " + table.name, state.db.warnings);
  const auto other = state.value_table_by_name.find(table.name);
  if (other != state.value_table_by_name.end()) {
    state.warn(keyword.line, "value table '" + table.name + "' is defined again; the last wins");
    state.db.value_tables[other->second] = std::move(table);
    return;
  }
  state.count_entries(1, keyword.line);
  state.value_table_by_name.emplace(table.name, state.db.value_tables.size());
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
    parse_entries(state, "VAL_ " + variable);
    cursor.end_statement("VAL_ " + variable, state.db.warnings);
    return;
  }
  const uint64_t dbc_id = cursor.expect_unsigned("the message id", UINT32_MAX);
  const std::string name = cursor.expect_name("the signal name");
  auto entries = parse_entries(state, "VAL_ " + std::to_string(dbc_id) + " " + name);
  cursor.end_statement("VAL_ " + std::to_string(dbc_id) + " " + name, state.db.warnings);
  if (DbcSignal* signal = state.signal_for(dbc_id, name, keyword.line, "VAL_"))
    signal->value_descriptions = std::move(entries);
}

// SIG_VALTYPE_ (IEEE float signals) and SG_MUL_VAL_ (extended multiplexing): statements that
// add to a signal defined earlier.
void parse_signal_value_type(DbcParseState& state) {
  DbcCursor& cursor = state.cursor;
  const DbcToken keyword = cursor.next();
  const uint64_t dbc_id = cursor.expect_unsigned("the message id", UINT32_MAX);
  const std::string name = cursor.expect_name("the signal name");
  cursor.accept_punctuation(':');  // CANdb++ writes it; some generators leave it out
  const DbcToken type_token = cursor.peek();
  const uint64_t type =
      cursor.expect_unsigned("the value type (0 integer, 1 IEEE float, 2 IEEE double)", 2);
  cursor.end_statement("SIG_VALTYPE_", state.db.warnings);
  DbcSignal* signal = state.signal_for(dbc_id, name, keyword.line, "SIG_VALTYPE_");
  if (signal == nullptr) return;
  const uint32_t bits = type == 1 ? 32 : 64;
  if (type != 0 && signal->length != bits)
    cursor.fail_at(type_token, "signal '" + name + "' is " + std::to_string(signal->length) +
                                   " bits long (line " + std::to_string(signal->line) + "), but " +
                                   (type == 1 ? "an IEEE float" : "an IEEE double") + " has " +
                                   std::to_string(bits));
  signal->value_type = type == 0   ? DbcValueType::kInteger
                       : type == 1 ? DbcValueType::kFloat32
                                   : DbcValueType::kFloat64;
}

void parse_mux_ranges(DbcParseState& state) {
  DbcCursor& cursor = state.cursor;
  const DbcToken keyword = cursor.next();
  const uint64_t dbc_id = cursor.expect_unsigned("the message id", UINT32_MAX);
  const std::string name = cursor.expect_name("the signal name");
  const std::string switch_name = cursor.expect_name("the multiplexer switch name");
  std::vector<DbcMuxRange> ranges;
  while (!cursor.at_statement_end()) {
    // "3-5" is one word to the lexer.
    const DbcToken token = cursor.peek();
    const std::string word = cursor.expect_word("a value range such as 3-5");
    const size_t dash = word.find('-');
    const auto low = parse_dbc_unsigned(word.substr(0, dash));
    const auto high =
        dash == std::string::npos ? std::nullopt : parse_dbc_unsigned(word.substr(dash + 1));
    if (!low || !high) cursor.fail_at(token, "expected a value range such as 3-5");
    if (*low > *high) cursor.fail_at(token, "value range ends below its start");
    state.count_entries(1, token.line);
    ranges.push_back({*low, *high});
    if (!cursor.accept_punctuation(',')) break;
  }
  if (ranges.empty()) cursor.fail("expected a value range such as 3-5");
  cursor.end_statement("SG_MUL_VAL_", state.db.warnings);
  if (DbcSignal* signal = state.signal_for(dbc_id, name, keyword.line, "SG_MUL_VAL_")) {
    signal->mux_switch = switch_name;
    signal->mux_ranges.insert(signal->mux_ranges.end(), ranges.begin(), ranges.end());
  }
}

}  // namespace flipnet::tools

// SIG_VALTYPE_ (IEEE float signals) and SG_MUL_VAL_ (extended multiplexing): statements that
// add to a signal defined earlier.
#include "tools/dbc/dbc_numbers.h"
#include "tools/dbc/dbc_parse_state.h"

namespace flipnet::tools {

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

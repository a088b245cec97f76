#include "tools/dbc/dbc_reader.h"

#include <string_view>
#include <utility>
#include <vector>

#include "tools/common/file_bytes.h"
#include "tools/dbc/dbc_error.h"
#include "tools/dbc/dbc_lexer.h"
#include "tools/dbc/dbc_numbers.h"
#include "tools/dbc/dbc_parse_state.h"

namespace flipnet::tools {

DbcDatabase read_dbc_file(const std::string& path) {
  const std::vector<uint8_t> bytes = read_file_bytes(path, FileKind{"DBC file", kMaxDbcBytes});
  return parse_dbc(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                   path);
}

// The statement loop: which parser reads which keyword, the header statements (VERSION, NS_,
// BS_, BU_), and the checks that need the whole file.
namespace {

// NS_ : <keyword> ... — the list of keywords the file may use. It has no ';'; it ends where
// BS_ (mandatory and next in every writer's order), BU_ or BO_ starts, which it never lists.
void parse_new_symbols(DbcCursor& cursor) {
  cursor.next();
  cursor.expect_punctuation(':', "':' after NS_");
  while (cursor.peek().kind == DbcTokenKind::kWord && !cursor.peek_word("BS_") &&
         !cursor.peek_word("BU_") && !cursor.peek_word("BO_"))
    cursor.next();
}

// BS_ : [<baudrate> : <BTR1> , <BTR2>] — obsolete bit timing, nearly always empty.
void parse_bit_timing(DbcCursor& cursor) {
  cursor.next();
  cursor.expect_punctuation(':', "':' after BS_");
  if (cursor.peek().kind != DbcTokenKind::kWord || !parse_dbc_unsigned(cursor.peek().text)) return;
  cursor.expect_unsigned("the baud rate", UINT64_MAX);
  cursor.expect_punctuation(':', "':' after the baud rate");
  cursor.expect_unsigned("BTR1", UINT64_MAX);
  cursor.expect_punctuation(',', "',' between BTR1 and BTR2");
  cursor.expect_unsigned("BTR2", UINT64_MAX);
}

// A vehicle has at most a few hundred ECUs; the production fixtures list at most 17
// (vw_mqb.dbc). 4,096 is 20 times a whole vehicle's worth.
constexpr size_t kMaxDbcNodes = 4096;

// BU_ : <node> ... — no ';'; the list ends at the next keyword.
void parse_nodes(DbcParseState& state) {
  DbcCursor& cursor = state.cursor;
  cursor.next();
  cursor.expect_punctuation(':', "':' after BU_");
  while (cursor.peek().kind == DbcTokenKind::kWord && !is_dbc_keyword(cursor.peek().text)) {
    const int line = cursor.peek().line;
    const std::string name = cursor.expect_name("a node name");
    if (name == "Vector__XXX") continue;  // "no node", not a node
    if (state.node_by_name.count(name) != 0) {
      state.warn(line, "node '" + name + "' is listed twice in BU_");
      continue;
    }
    if (state.db.nodes.size() == kMaxDbcNodes)
      throw_dbc_limit(state.db.file, line, "nodes", kMaxDbcNodes + 1, kMaxDbcNodes);
    state.node_by_name.emplace(name, state.db.nodes.size());
    state.db.nodes.push_back({name, "", line});
  }
}

void parse_statement(DbcParseState& state) {
  DbcCursor& cursor = state.cursor;
  const DbcToken& token = cursor.peek();
  if (token.kind != DbcTokenKind::kWord || !is_dbc_keyword(token.text))
    cursor.fail(token.kind == DbcTokenKind::kWord ? "unknown DBC keyword"
                                                  : "expected a DBC keyword to start a statement");
  const std::string keyword = token.text;
  if (keyword == "SG_") {
    // A signal belongs to the BO_ right above it, with only other SG_ lines in between.
    if (!state.signals_allowed) cursor.fail("SG_ outside a message: signals follow their BO_ line");
    parse_signal(state);
    return;
  }
  state.signals_allowed = false;
  state.open_message.reset();
  if (keyword == "BO_") {
    parse_message(state);
  } else if (keyword == "VERSION") {
    cursor.next();
    state.db.version = cursor.expect_string("the version");
  } else if (keyword == "NS_") {
    parse_new_symbols(cursor);
  } else if (keyword == "BS_") {
    parse_bit_timing(cursor);
  } else if (keyword == "BU_") {
    parse_nodes(state);
  } else if (keyword == "VAL_TABLE_") {
    parse_value_table(state);
  } else if (keyword == "VAL_") {
    parse_value_descriptions(state);
  } else if (keyword == "CM_") {
    parse_comment(state);
  } else if (keyword == "SIG_VALTYPE_") {
    parse_signal_value_type(state);
  } else if (keyword == "SG_MUL_VAL_") {
    parse_mux_ranges(state);
  } else if (keyword == "BA_DEF_") {
    parse_attribute_definition(state);
  } else if (keyword == "BA_DEF_DEF_") {
    parse_attribute_default(state);
  } else if (keyword == "BA_") {
    parse_attribute_value(state);
  } else {
    cursor.skip_statement(state.db.warnings);  // EV_, SIG_GROUP_, BO_TX_BU_, BA_DEF_REL_, ...
  }
}

// Lengths a frame can have (docs/can-codec.md, CanFrame): 0-8 classic, 12..64 in steps only for FD.
void check_frame_lengths(DbcParseState& state) {
  for (const DbcMessage& message : state.db.messages) {
    const uint32_t n = message.length;
    const bool fd_length =
        n <= 8 || n == 12 || n == 16 || n == 20 || n == 24 || n == 32 || n == 48 || n == 64;
    if (n > 8 && !message.fd)
      state.warn(message.line, "message '" + message.name + "' has " + std::to_string(n) +
                                   " bytes, more than classic CAN carries, but VFrameFormat does "
                                   "not make it CAN FD");
    else if (!fd_length)
      state.warn(message.line,
                 "message '" + message.name + "' has " + std::to_string(n) +
                     " bytes, not a CAN FD length: it is sent padded to the next one");
  }
}

}  // namespace

DbcDatabase parse_dbc(std::string_view text, const std::string& file) {
  DbcParseState state(text, file);
  while (!state.cursor.at_end()) {
    parse_statement(state);
    // The cursor adds its missing-';' warnings without the state: counted here.
    state.check_warnings(state.cursor.peek().line);
  }
  apply_attributes(state);
  check_frame_lengths(state);
  return std::move(state.db);
}

}  // namespace flipnet::tools

// CM_: comments on the database, a node, a message or a signal.
#include "tools/dbc/dbc_parse_state.h"

namespace flipnet::tools {

void parse_comment(DbcParseState& state) {
  DbcCursor& cursor = state.cursor;
  const DbcToken keyword = cursor.next();
  const int line = keyword.line;
  if (cursor.peek().kind == DbcTokenKind::kString) {
    state.db.comment = cursor.next().text;
  } else if (cursor.accept_word("BU_")) {
    const std::string node = cursor.expect_name("the node name");
    const std::string text = cursor.expect_string("the comment");
    bool found = false;
    for (DbcNode& candidate : state.db.nodes) {
      if (candidate.name == node) {
        candidate.comment = text;
        found = true;
      }
    }
    if (!found) state.warn(line, "CM_ for node '" + node + "', which BU_ does not list; ignored");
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

}  // namespace flipnet::tools

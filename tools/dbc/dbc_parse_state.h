// What the statement parsers (dbc_*_parser.cc, dbc_attributes.cc) share while one file is read: the
// cursor, the database being built, the message index by DBC id and the attributes, which are
// applied only once the whole file is read because BA_DEF_DEF_ defaults may come after the BA_
// values.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "tools/dbc/dbc_cursor.h"
#include "tools/dbc/dbc_model.h"

namespace flipnet::tools {

enum class DbcObjectKind { kDatabase, kNode, kMessage, kSignal, kEnvironmentVariable };
enum class DbcAttributeType { kInt, kHex, kFloat, kString, kEnum };

struct DbcAttributeValue {  // one value of BA_ or BA_DEF_DEF_, as written
  bool is_string = false;
  std::string text;  // the string, or the number's word
  int line = 0;
};

struct DbcAttributeDefinition {  // BA_DEF_
  DbcObjectKind object = DbcObjectKind::kDatabase;
  DbcAttributeType type = DbcAttributeType::kInt;
  std::vector<std::string> enum_names;
  int line = 0;
};

struct DbcAttributeAssignment {  // BA_ on a message or a signal (the only ones applied)
  std::string name;
  DbcObjectKind object = DbcObjectKind::kMessage;
  size_t message = 0;  // index into db.messages
  size_t signal = 0;   // index into that message's signals, for kSignal
  DbcAttributeValue value;
};

struct DbcParseState {
  // `text` must outlive the state.
  DbcParseState(std::string_view text, const std::string& file);

  // Each warning is kept; beyond kMaxDbcWarnings the file is refused (check_warnings).
  void warn(int line, const std::string& what);
  void check_warnings(int line) const;
  // Counts `count` more entries against kMaxDbcEntries (receivers, value descriptions, enum names,
  // mux ranges, attribute definitions, defaults and values, value tables) and refuses beyond it.
  void count_entries(size_t count, int line);
  // The message a CM_/VAL_/BA_/SIG_VALTYPE_/SG_MUL_VAL_ names by its DBC id, or nullptr with a
  // warning if there is none (a stale entry); silently nullptr for VECTOR__INDEPENDENT_SIG_MSG.
  DbcMessage* message_for(uint64_t dbc_id, int line, const std::string& statement);
  // Same for a signal of that message.
  DbcSignal* signal_for(uint64_t dbc_id, const std::string& signal, int line,
                        const std::string& statement);

  DbcCursor cursor;
  DbcDatabase db;
  // Hashed indexes, so each duplicate check and lookup by name costs the same however many
  // objects the file has.
  std::unordered_map<std::string, size_t> node_by_name;         // into db.nodes
  std::unordered_map<std::string, size_t> message_by_name;      // into db.messages
  std::unordered_map<std::string, size_t> value_table_by_name;  // into db.value_tables
  // One per db.messages entry: its signals by name.
  std::vector<std::unordered_map<std::string, size_t>> signal_by_name;
  size_t signal_count = 0;                       // over all messages
  size_t entry_count = 0;                        // what count_entries counted
  std::map<uint64_t, size_t> message_by_dbc_id;  // the id as written, bit 31 included
  std::set<uint64_t> skipped_dbc_ids;            // VECTOR__INDEPENDENT_SIG_MSG
  // After a BO_ and its SG_ lines only: SG_ is allowed there and nowhere else.
  bool signals_allowed = false;
  // The message those SG_ lines belong to, or nullopt when they are read and dropped
  // (VECTOR__INDEPENDENT_SIG_MSG).
  std::optional<size_t> open_message;
  std::map<std::string, DbcAttributeDefinition> attribute_definitions;
  std::map<std::string, DbcAttributeValue> attribute_defaults;
  std::vector<DbcAttributeAssignment> attribute_assignments;
};

// Statement parsers: each starts at its keyword and consumes the statement with its ';'.
void parse_message(DbcParseState& state);               // BO_
void parse_signal(DbcParseState& state);                // SG_
void parse_value_table(DbcParseState& state);           // VAL_TABLE_
void parse_value_descriptions(DbcParseState& state);    // VAL_
void parse_comment(DbcParseState& state);               // CM_
void parse_signal_value_type(DbcParseState& state);     // SIG_VALTYPE_
void parse_mux_ranges(DbcParseState& state);            // SG_MUL_VAL_
void parse_attribute_definition(DbcParseState& state);  // BA_DEF_
void parse_attribute_default(DbcParseState& state);     // BA_DEF_DEF_
void parse_attribute_value(DbcParseState& state);       // BA_

// After the last statement: GenMsgCycleTime, VFrameFormat and GenSigStartValue with their
// defaults into the messages and signals.
void apply_attributes(DbcParseState& state);

}  // namespace flipnet::tools

#include "tools/dbc/dbc_parse_state.h"

#include <utility>

#include "tools/dbc/dbc_error.h"

namespace flipnet::tools {

DbcParseState::DbcParseState(std::vector<DbcToken> tokens, const std::string& file)
    : cursor(std::move(tokens), file) {
  db.file = file;
}

void DbcParseState::warn(int line, const std::string& what) {
  db.warnings.push_back(dbc_message(db.file, line, what));
}

DbcMessage* DbcParseState::message_for(uint64_t dbc_id, int line, const std::string& statement) {
  const auto it = message_by_dbc_id.find(dbc_id);
  if (it != message_by_dbc_id.end()) return &db.messages[it->second];
  if (skipped_dbc_ids.count(dbc_id) == 0)
    warn(line, statement + " for message id " + std::to_string(dbc_id) +
                   ", which no BO_ defines; ignored");
  return nullptr;
}

DbcSignal* DbcParseState::signal_for(uint64_t dbc_id, const std::string& signal, int line,
                                     const std::string& statement) {
  DbcMessage* message = message_for(dbc_id, line, statement);
  if (message == nullptr) return nullptr;
  for (DbcSignal& candidate : message->signals)
    if (candidate.name == signal) return &candidate;
  // Vehicles' files keep comments of signals removed long ago (vw_mqb.dbc has 17).
  warn(line, statement + " for signal '" + signal + "', which message '" + message->name +
                 "' does not have; ignored");
  return nullptr;
}

}  // namespace flipnet::tools

#include "tools/dbc/dbc_parse_state.h"

#include <utility>

#include "tools/dbc/dbc_error.h"

namespace flipnet::tools {

namespace {

// The production files under tests/fixtures/third_party/dbc have at most 32 warnings
// (toyota_2017_ref_pt.dbc); a file with 10,000 is too damaged to bind signals from, and each
// kept warning costs a line of text.
constexpr size_t kMaxDbcWarnings = 10000;

// Receivers, value descriptions, enum names, mux ranges and attributes each cost 16-130 bytes
// for as little as 2 bytes of file. vw_mqb.dbc, the largest production fixture, has 2,476 of
// them; 2^20 is 400 times that and bounds them to about 130 MiB.
constexpr size_t kMaxDbcEntries = size_t{1} << 20;

}  // namespace

DbcParseState::DbcParseState(std::string_view text, const std::string& file) : cursor(text, file) {
  db.file = file;
}

void DbcParseState::warn(int line, const std::string& what) {
  db.warnings.push_back(dbc_message(db.file, line, what));
  check_warnings(line);
}

void DbcParseState::check_warnings(int line) const {
  if (db.warnings.size() > kMaxDbcWarnings)
    throw_dbc_limit(db.file, line, "warnings", db.warnings.size(), kMaxDbcWarnings);
}

void DbcParseState::count_entries(size_t count, int line) {
  entry_count += count;
  if (entry_count > kMaxDbcEntries)
    throw_dbc_limit(db.file, line,
                    "receivers, value descriptions, enum names, mux ranges and attributes",
                    entry_count, kMaxDbcEntries);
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
  const auto& by_name = signal_by_name[static_cast<size_t>(message - db.messages.data())];
  const auto it = by_name.find(signal);
  if (it != by_name.end()) return &message->signals[it->second];
  // Vehicles' files keep comments of signals removed long ago (vw_mqb.dbc has 17).
  warn(line, statement + " for signal '" + signal + "', which message '" + message->name +
                 "' does not have; ignored");
  return nullptr;
}

}  // namespace flipnet::tools

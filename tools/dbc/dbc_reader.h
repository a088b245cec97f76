// The DBC reader's entry point for tools: a file path in, the database out.
#pragma once

#include <cstdint>
#include <string>

#include "tools/dbc/dbc_model.h"

namespace flipnet::tools {

// The largest DBC of a whole vehicle is a few MB; a file beyond this is not a DBC.
inline constexpr uint64_t kMaxDbcBytes = uint64_t{64} << 20;

// Reads `path` whole (read_file_bytes) and parses it (parse_dbc); messages name `path`.
// Throws ToolError.
DbcDatabase read_dbc_file(const std::string& path);

// DBC text to DbcDatabase: the subset vehicles ship (docs/dbc.md). Statements the exporter has no
// use for (NS_, BS_, EV_, SIG_GROUP_, BA_DEF_REL_, ...) are parsed to their ';' and dropped.
// `file` only names the source in messages. Throws ToolError "FILE:LINE: what (near 'token')"
// for a malformed statement, an unknown keyword, a signal of 0 or more than 64 bits, a float
// signal that is not 32/64 bits, a message id or name used twice, a signal name used twice in
// a message, and an applied attribute (GenMsgCycleTime, VFrameFormat, GenSigStartValue) with a
// value of the wrong kind. What is odd but readable becomes DbcDatabase::warnings.
DbcDatabase parse_dbc(const std::string& text, const std::string& file);

}  // namespace flipnet::tools

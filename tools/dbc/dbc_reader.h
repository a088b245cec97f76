// The DBC reader's entry point for tools: a file path in, the database out.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "tools/dbc/dbc_model.h"

namespace flipnet::tools {

// The largest DBC of a whole vehicle is a few MB (the production fixtures: at most 127 KB,
// vw_mqb.dbc); a file beyond this is not a DBC. The reader keeps the file and, by the limits of
// the statement parsers, at most a few hundred MiB more.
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
// Refuses (ToolError naming the limit and the value) a line longer than 1 MiB, more than 65,536
// messages, 262,144 signals, 4,096 signals in one message, 4,096 nodes, 65,536 entries in one
// VAL_ or VAL_TABLE_, 2^20 entries of lists and attributes, or 10,000 warnings (docs/dbc.md).
DbcDatabase parse_dbc(std::string_view text, const std::string& file);

}  // namespace flipnet::tools

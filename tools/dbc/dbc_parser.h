// DBC text to DbcDatabase: the subset vehicles ship (docs/dbc.md). Statements the exporter has no
// use for (NS_, BS_, EV_, SIG_GROUP_, BA_DEF_REL_, ...) are parsed to their ';' and dropped.
#pragma once

#include <string>

#include "tools/dbc/dbc_model.h"

namespace flipnet::tools {

// `file` only names the source in messages. Throws ToolError "FILE:LINE: what (near 'token')"
// for a malformed statement, an unknown keyword, a signal of 0 or more than 64 bits, a float
// signal that is not 32/64 bits, a message id or name used twice, a signal name used twice in
// a message, and an applied attribute (GenMsgCycleTime, VFrameFormat, GenSigStartValue) with a
// value of the wrong kind. What is odd but readable becomes DbcDatabase::warnings.
DbcDatabase parse_dbc(const std::string& text, const std::string& file);

}  // namespace flipnet::tools

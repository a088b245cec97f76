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

}  // namespace flipnet::tools

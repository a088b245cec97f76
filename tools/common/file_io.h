// Files for the host tool: writes that never leave a half-written output and never replace an
// existing one unless asked (--force). Whole-file reads are read_file_bytes (file_bytes.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flipnet::tools {

// Writes `bytes` to a temporary file beside `path`, flushes it to disk, then moves it into place:
// with `force` by rename() (replacing any file), without by link() (which fails if `path`
// exists, so even a file created meanwhile is never overwritten). Throws ToolError.
void write_file_atomically(const std::string& path, const std::string& bytes, bool force);
void write_file_atomically(const std::string& path, const std::vector<uint8_t>& bytes, bool force);

}  // namespace flipnet::tools

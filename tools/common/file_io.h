// Files for the host tool: writes that never leave a half-written output and never replace an
// existing one unless asked (--force). Whole-file reads are read_file_bytes (file_bytes.h).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace flipnet::tools {

// Writes `bytes` to a temporary file beside `path`, flushes it to disk, then moves it into place:
// with `force` by rename() (replacing any file), without by link() (which fails if `path`
// exists, so even a file created meanwhile is never overwritten). Throws ToolError.
void write_file_atomically(const std::string& path, const std::string& bytes, bool force);
void write_file_atomically(const std::string& path, const std::vector<uint8_t>& bytes, bool force);

// An output a tool writes when its run ends: `flag` names it in errors ("--json"), an empty
// `path` means not asked for.
struct OutputFlag {
  const char* flag;
  const std::string& path;
};

// Checked before any work, so that a run of hours never ends in a refusal: two flags naming one
// file, an existing file without `force`, and (unless `devices_allowed`, for a writer that
// writes a device or pipe in place) an existing path that is not a regular file are refused,
// naming the flag. Throws ToolError. The writer checks again when it writes.
void check_outputs_free(std::initializer_list<OutputFlag> outputs, bool force,
                        bool devices_allowed = false);

}  // namespace flipnet::tools

// Reads a whole checkpoint into memory once: the readers parse and the SHA-256 hashes the very
// same bytes, so a file changing underneath cannot make the hash describe something else.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flipnet::tools {

// Throws ToolError naming `path` if it cannot be opened or read, or is not a regular file.
std::vector<uint8_t> read_file_bytes(const std::string& path);

}  // namespace flipnet::tools

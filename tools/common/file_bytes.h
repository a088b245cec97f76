// Reads a whole input file (a checkpoint, a DBC) into memory once: the checkpoint readers parse and
// the SHA-256 hashes the very same bytes, so a file changing underneath cannot make the hash
// describe something else.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flipnet::tools {

// Checkpoints of ECU policies are kilobytes to megabytes; a file beyond this is a mistake
// (a large language model, a disk image) and would need several times its size in memory.
inline constexpr uint64_t kMaxCheckpointBytes = uint64_t{2} << 30;  // 2 GiB

// Throws ToolError naming `path` if it cannot be opened or read, is not a regular file, or is
// larger than `max_bytes`.
std::vector<uint8_t> read_file_bytes(const std::string& path,
                                     uint64_t max_bytes = kMaxCheckpointBytes);

}  // namespace flipnet::tools

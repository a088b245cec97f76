// Reads a whole input file (a checkpoint, a config, a DBC, a blob) into memory once: the
// checkpoint readers parse and the SHA-256 hashes the very same bytes, so a file changing
// underneath cannot make the hash describe something else.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flipnet::tools {

// What a file is read as: its name in messages and the most bytes a real one of the kind has,
// with headroom. The size is checked against it before a byte is read.
struct FileKind {
  const char* name;  // "checkpoint", "JSON config", "DBC file", "blob"
  uint64_t max_bytes;
};

// A torch.save zip, a safetensors file or a GOPS apprfunc file. ECU policies are kilobytes to
// megabytes (the largest GOPS fixture is 105 KB); 256 MiB holds a 64 M-parameter float32
// network with room to spare, and keeps the file plus its widened tensors (tensor_shape.h,
// kMaxCheckpointElements) inside 1 GiB.
inline constexpr FileKind kCheckpointFile{"checkpoint", uint64_t{256} << 20};

// A GOPS config.json: the fixtures' are 1.7 and 3 KB; a few hundred settings with per-observation
// lists of thousands of numbers stay far below 4 MiB.
inline constexpr FileKind kJsonConfigFile{"JSON config", uint64_t{4} << 20};

// A FlipNet blob: its weights are float32, at most 4 bytes per element of the 128 Mi bytes a
// checkpoint at its element cap converts to; 256 MiB is that with its records and headroom.
inline constexpr FileKind kBlobFile{"blob", uint64_t{256} << 20};

// Throws ToolError naming `path` and the kind if it cannot be opened or read, is not a regular
// file, declares more than `kind.max_bytes`, or yields more (or fewer) bytes than it declared (a
// /proc pseudo-file declares 0 and yields gigabytes; a file that changes while read).
std::vector<uint8_t> read_file_bytes(const std::string& path, const FileKind& kind);

}  // namespace flipnet::tools

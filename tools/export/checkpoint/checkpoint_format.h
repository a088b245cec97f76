// Which kind of checkpoint a file is, told from its first bytes (docs/checkpoint-formats.md section
// 1), never from its extension: GOPS saves zips as .pkl, and people rename files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flipnet::tools {

enum class CheckpointFormat {
  kTorchZip,       // PK 03 04: torch.save >= 1.6 (TorchScript zips are told apart when read)
  kSafetensors,    // u64 LE N, then '{'
  kTorchLegacy,    // the pre-1.6 pickle stream with its magic number
  kTorchObsolete,  // PYTORCH1 or a tar archive (PyTorch < 0.4)
  kPlainPickle,    // a pickle without the torch magic (pickle.dump, not torch.save)
  kUnknown,
};

CheckpointFormat detect_checkpoint_format(const std::vector<uint8_t>& bytes);

// For the formats that are recognised but not read: throws ToolError saying what the file is and
// how to produce a readable one. Does nothing for kTorchZip and kSafetensors.
void refuse_unreadable_format(CheckpointFormat format, const std::vector<uint8_t>& bytes,
                              const std::string& display_name);

}  // namespace flipnet::tools

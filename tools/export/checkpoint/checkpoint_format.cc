#include "tools/export/checkpoint/checkpoint_format.h"

#include <cstring>

#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

// PROTO 2, LONG1 of 10 bytes = 0x1950a86a20f9469cfc6c, torch's legacy magic number.
const uint8_t kLegacyMagic[] = {0x80, 0x02, 0x8a, 0x0a, 0x6c, 0xfc, 0x9c,
                                0x46, 0xf9, 0x20, 0x6a, 0xa8, 0x50, 0x19};

bool starts_with(const std::vector<uint8_t>& bytes, const void* prefix, size_t n) {
  return bytes.size() >= n && std::memcmp(bytes.data(), prefix, n) == 0;
}

bool is_tar(const std::vector<uint8_t>& bytes) {
  return bytes.size() >= 262 && std::memcmp(bytes.data() + 257, "ustar", 5) == 0;
}

}  // namespace

CheckpointFormat detect_checkpoint_format(const std::vector<uint8_t>& bytes) {
  if (starts_with(bytes, "PK\x03\x04", 4)) return CheckpointFormat::kTorchZip;
  if (starts_with(bytes, kLegacyMagic, sizeof kLegacyMagic)) return CheckpointFormat::kTorchLegacy;
  if (starts_with(bytes, "PYTORCH1", 8) || is_tar(bytes)) return CheckpointFormat::kTorchObsolete;
  if (bytes.size() >= 9 && bytes[8] == '{') return CheckpointFormat::kSafetensors;
  if (!bytes.empty() && bytes[0] == 0x80) return CheckpointFormat::kPlainPickle;
  return CheckpointFormat::kUnknown;
}

void refuse_unreadable_format(CheckpointFormat format, const std::vector<uint8_t>& bytes,
                              const std::string& display_name) {
  switch (format) {
    case CheckpointFormat::kTorchZip:
    case CheckpointFormat::kSafetensors:
      return;
    case CheckpointFormat::kTorchLegacy:
      throw ToolError(display_name +
                      ": legacy torch.save format (PyTorch < 1.6, or "
                      "_use_new_zipfile_serialization=False) is not supported; load it and "
                      "re-save with torch>=1.6 torch.save(state_dict, path)");
    case CheckpointFormat::kTorchObsolete:
      throw ToolError(display_name +
                      ": obsolete PyTorch checkpoint format (PYTORCH1 / tar, "
                      "PyTorch < 0.4) is not supported; load it and re-save with torch>=1.6 "
                      "torch.save(state_dict, path)");
    case CheckpointFormat::kPlainPickle:
      throw ToolError(display_name +
                      ": a plain Python pickle, not a torch.save checkpoint; "
                      "save the state dict with torch.save(model.state_dict(), path)");
    case CheckpointFormat::kUnknown:
      break;
  }
  if (bytes.empty()) throw ToolError(display_name + ": file is empty");
  static const char kDigits[] = "0123456789abcdef";
  std::string head;
  for (size_t i = 0; i < bytes.size() && i < 8; ++i) {
    head += i > 0 ? " " : "";
    head += kDigits[bytes[i] >> 4];
    head += kDigits[bytes[i] & 0xf];
  }
  throw ToolError(display_name + ": not a recognised checkpoint (first bytes " + head +
                  "); expected a torch.save zip (PK 03 04) or a safetensors file");
}

}  // namespace flipnet::tools

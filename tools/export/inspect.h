// --inspect: what a blob holds, for people. The blob is validated by the runtime first
// (BlobView::open); a blob it refuses is reported with the runtime's own message.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flipnet::tools {

struct InspectReport {
  std::string text;
  bool ok = false;    // the runtime opened, prepared and self-tested the blob
  std::string error;  // the runtime's message when !ok
};

// Does the file start with the blob magic "FLIPNET\0"? False if unreadable or shorter.
bool looks_like_blob(const std::string& path);

// Throws ToolError (with the runtime's message) if BlobView::open refuses the bytes; a blob that
// opens but fails prepare_model, init or the self-test is described, with ok = false.
InspectReport inspect_blob(const std::vector<uint8_t>& bytes, const std::string& path);

}  // namespace flipnet::tools

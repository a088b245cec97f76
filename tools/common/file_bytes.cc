#include "tools/common/file_bytes.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "tools/common/tool_error.h"

namespace flipnet::tools {

std::vector<uint8_t> read_file_bytes(const std::string& path, uint64_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw ToolError(path + ": no such file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw ToolError(path + ": not a regular file");
  }
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw ToolError(path + ": cannot open: " + std::strerror(errno));

  // Read in chunks instead of trusting a size taken before the read.
  std::vector<uint8_t> bytes;
  uint8_t chunk[1 << 16];
  for (;;) {
    const size_t n = std::fread(chunk, 1, sizeof chunk, file.get());
    if (bytes.size() + n > max_bytes) {
      throw ToolError(path + ": larger than " + std::to_string(max_bytes) +
                      " bytes; not a control-policy checkpoint");
    }
    bytes.insert(bytes.end(), chunk, chunk + n);
    if (n < sizeof chunk) break;
  }
  if (std::ferror(file.get())) throw ToolError(path + ": read error: " + std::strerror(errno));
  return bytes;
}

}  // namespace flipnet::tools

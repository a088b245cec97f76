#include "tools/common/file_io.h"

#include <sys/stat.h>

#include "tools/common/temporary_file.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

void write_bytes(const std::string& path, const uint8_t* data, size_t size, bool force) {
  struct stat st {};
  if (!force && ::stat(path.c_str(), &st) == 0)
    throw ToolError("output " + path + " already exists; pass --force to overwrite it");
  // The output replaces the file there by rename, which would swap a device (/dev/null) or a
  // pipe for a regular file: only regular files are overwritten.
  if (force && ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw ToolError("output " + path + " is not a regular file");
  TemporaryFile temporary(path);
  temporary.write(data, size);
  temporary.commit(force);
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& bytes, bool force) {
  write_bytes(path, reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), force);
}

void write_file_atomically(const std::string& path, const std::vector<uint8_t>& bytes, bool force) {
  write_bytes(path, bytes.data(), bytes.size(), force);
}

void check_outputs_free(std::initializer_list<OutputFlag> outputs, bool force,
                        bool devices_allowed) {
  for (auto output = outputs.begin(); output != outputs.end(); ++output) {
    if (output->path.empty()) continue;
    for (auto earlier = outputs.begin(); earlier != output; ++earlier) {
      if (earlier->path == output->path)
        throw ToolError(std::string(earlier->flag) + " and " + output->flag +
                        " name the same file " + output->path);
    }
    struct stat st {};
    if (::stat(output->path.c_str(), &st) != 0) continue;
    const std::string named = std::string(output->flag) + " " + output->path;
    if (!S_ISREG(st.st_mode)) {
      if (devices_allowed) continue;
      throw ToolError(named + ": not a regular file");
    }
    if (!force) throw ToolError(named + ": exists; pass --force to replace it");
  }
}

}  // namespace flipnet::tools

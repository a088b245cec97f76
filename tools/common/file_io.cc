#include "tools/common/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iterator>

#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

std::string os_error() {
  return std::strerror(errno);
}

void write_all(int fd, const uint8_t* data, size_t size, const std::string& path) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw ToolError("cannot write " + path + ": " + os_error());
    data += n;
    size -= static_cast<size_t>(n);
  }
}

void write_bytes(const std::string& path, const uint8_t* data, size_t size, bool force) {
  struct stat st {};
  if (!force && ::stat(path.c_str(), &st) == 0)
    throw ToolError("output " + path + " already exists; pass --force to overwrite it");
  // The blob replaces the output by rename, which would swap a device (/dev/null) or a pipe for
  // a regular file: only regular files are overwritten.
  if (force && ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw ToolError("output " + path + " is not a regular file");
  std::string temp = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(&temp[0]);
  if (fd < 0) throw ToolError("cannot create a temporary file beside " + path + ": " + os_error());
  try {
    write_all(fd, data, size, temp);
    if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0)
      throw ToolError("cannot write " + temp + ": " + os_error());
    if (::close(fd) != 0) throw ToolError("cannot write " + temp + ": " + os_error());
  } catch (...) {
    ::close(fd);
    ::unlink(temp.c_str());
    throw;
  }
  if (force) {
    if (::rename(temp.c_str(), path.c_str()) != 0) {
      const std::string error = os_error();
      ::unlink(temp.c_str());
      throw ToolError("cannot move " + temp + " to " + path + ": " + error);
    }
    return;
  }
  if (::link(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    if (error == EEXIST)
      throw ToolError("output " + path + " already exists; pass --force to overwrite it");
    throw ToolError("cannot create " + path + ": " + std::strerror(error));
  }
  ::unlink(temp.c_str());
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

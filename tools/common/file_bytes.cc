#include "tools/common/file_bytes.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

// Up to `n` bytes into `out`, retrying interrupted and short reads; fewer only at end of file.
size_t read_up_to(int fd, uint8_t* out, size_t n, const std::string& path) {
  size_t done = 0;
  while (done < n) {
    const ssize_t got = ::read(fd, out + done, n - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw ToolError(path + ": read error: " + std::strerror(errno));
    if (got == 0) break;
    done += static_cast<size_t>(got);
  }
  return done;
}

}  // namespace

std::vector<uint8_t> read_file_bytes(const std::string& path, const FileKind& kind) {
  const std::string what = path + ": " + kind.name;
  const Descriptor file(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK));
  if (file.get() < 0) {
    if (errno == ENOENT) throw ToolError(path + ": no such file");
    throw ToolError(path + ": cannot open: " + std::strerror(errno));
  }
  struct stat info {};
  if (::fstat(file.get(), &info) != 0)
    throw ToolError(path + ": cannot stat: " + std::strerror(errno));
  if (!S_ISREG(info.st_mode)) throw ToolError(path + ": not a regular file");
  const uint64_t size = static_cast<uint64_t>(info.st_size);
  if (size > kind.max_bytes) {
    throw ToolError(what + " of " + std::to_string(size) + " bytes is too large; the limit is " +
                    std::to_string(kind.max_bytes));
  }

  // Exactly the declared size, then one probe: a file that yields more is not what it said.
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  const size_t got = read_up_to(file.get(), bytes.data(), bytes.size(), path);
  if (got < bytes.size()) {
    throw ToolError(what + " ended after " + std::to_string(got) + " of its declared " +
                    std::to_string(size) + " bytes (changed while being read)");
  }
  uint8_t probe[4096];
  if (read_up_to(file.get(), probe, sizeof probe, path) != 0) {
    throw ToolError(what + " yields more bytes than its declared size of " + std::to_string(size) +
                    " (a pseudo-file such as /proc/self/pagemap?); only regular files are read");
  }
  return bytes;
}

}  // namespace flipnet::tools

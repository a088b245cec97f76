#include "ports/linux/file_bytes.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace flipnet::linux_port {

namespace {
constexpr size_t kAlignment = 16;
constexpr size_t kMaxFileBytes = 0xFFFFFFFFu;  // blobs index with u32 offsets
}  // namespace

FileBytes::~FileBytes() {
  std::free(data_);
}

bool FileBytes::read(const char* path, char* error, size_t error_size) {
  std::free(data_);
  data_ = nullptr;
  size_ = 0;
  const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    std::snprintf(error, error_size, "%s: %s", path, std::strerror(errno));
    return false;
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    std::snprintf(error, error_size, "%s: not a regular file", path);
    ::close(fd);
    return false;
  }
  const size_t size = static_cast<size_t>(info.st_size);
  if (size > kMaxFileBytes) {
    std::snprintf(error, error_size, "%s: file too large (%zu bytes)", path, size);
    ::close(fd);
    return false;
  }
  const size_t rounded = (size + kAlignment - 1) / kAlignment * kAlignment;
  data_ =
      static_cast<uint8_t*>(std::aligned_alloc(kAlignment, rounded == 0 ? kAlignment : rounded));
  if (data_ == nullptr) {
    std::snprintf(error, error_size, "%s: out of memory", path);
    ::close(fd);
    return false;
  }
  size_t done = 0;
  while (done < size) {
    const ssize_t got = ::read(fd, data_ + done, size - done);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) {
      std::snprintf(error, error_size, "%s: read failed: %s", path,
                    got < 0 ? std::strerror(errno) : "file shrank while reading");
      ::close(fd);
      return false;
    }
    done += static_cast<size_t>(got);
  }
  ::close(fd);
  size_ = size;
  return true;
}

}  // namespace flipnet::linux_port

#include "ports/linux/loaded_policy.h"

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

// Reads the whole regular file at `path` into fresh 16-byte aligned memory (*data, to free).
bool read_aligned(const char* path, uint8_t** data, size_t* size, char* error, size_t error_size) {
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
  const size_t bytes = static_cast<size_t>(info.st_size);
  if (bytes > kMaxFileBytes) {
    std::snprintf(error, error_size, "%s: file too large (%zu bytes)", path, bytes);
    ::close(fd);
    return false;
  }
  const size_t rounded = (bytes + kAlignment - 1) / kAlignment * kAlignment;
  *data =
      static_cast<uint8_t*>(std::aligned_alloc(kAlignment, rounded == 0 ? kAlignment : rounded));
  if (*data == nullptr) {
    std::snprintf(error, error_size, "%s: out of memory", path);
    ::close(fd);
    return false;
  }
  size_t done = 0;
  while (done < bytes) {
    const ssize_t got = ::read(fd, *data + done, bytes - done);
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
  *size = bytes;
  return true;
}

}  // namespace

LoadedPolicy::~LoadedPolicy() {
  std::free(arena_);
  std::free(file_);
}

bool LoadedPolicy::load(const char* path, bool self_test, char* error, size_t error_size) {
  if (attempted_) return open_as(path, ByteSpan(), self_test, error, error_size);
  size_t size = 0;
  if (!read_aligned(path, &file_, &size, error, error_size)) {
    attempted_ = true;
    return false;
  }
  return open_as(path, ByteSpan(file_, size), self_test, error, error_size);
}

bool LoadedPolicy::open(ByteSpan bytes, bool self_test, char* error, size_t error_size) {
  return open_as("blob", bytes, self_test, error, error_size);
}

bool LoadedPolicy::open_as(const char* name, ByteSpan bytes, bool self_test, char* error,
                           size_t error_size) {
  // A second load would free weights and arena the initialised policy still points into.
  if (attempted_) {
    std::snprintf(error, error_size, "%s: a LoadedPolicy loads one blob; use a new one", name);
    return false;
  }
  attempted_ = true;
  char reason[160];
  Status status = BlobView::open(bytes, &view_);
  if (status.ok()) status = prepare_model(view_, &model_);
  if (!status.ok()) {
    std::snprintf(error, error_size, "%s: %s", name, format_status(status, reason, sizeof reason));
    return false;
  }
  arena_size_ = Policy::arena_bytes(model_);
  if (arena_size_ == 0) {
    std::snprintf(error, error_size, "%s: model cannot run on this runtime", name);
    return false;
  }
  arena_ = static_cast<uint8_t*>(std::aligned_alloc(16, (arena_size_ + 15) / 16 * 16));
  if (arena_ == nullptr) {
    std::snprintf(error, error_size, "%s: out of memory for a %zu-byte arena", name, arena_size_);
    return false;
  }
  std::memset(arena_, 0, arena_size_);  // touch every page now, not on the first step
  status = policy_.init(model_, MutableByteSpan(arena_, arena_size_));
  if (status.ok() && self_test && model_.self_test_input.record != nullptr) {
    float worst = 0.0f;
    status = policy_.run_self_test(&worst);
    if (!status.ok()) {
      std::snprintf(error, error_size, "%s: %s, worst relative error %.3g", name,
                    format_status(status, reason, sizeof reason), static_cast<double>(worst));
      return false;
    }
  }
  if (!status.ok()) {
    std::snprintf(error, error_size, "%s: %s", name, format_status(status, reason, sizeof reason));
    return false;
  }
  return true;
}

}  // namespace flipnet::linux_port

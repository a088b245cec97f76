#include "tools/common/streamed_output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tools/common/tool_error.h"

namespace flipnet::tools {

StreamedOutput::Buffer::Buffer() {
  setp(data_, data_ + sizeof data_);
}

void StreamedOutput::Buffer::attach(int fd, TemporaryFile* temporary) {
  fd_ = fd;
  temporary_ = temporary;
}

bool StreamedOutput::Buffer::drain() {
  const char* from = pbase();
  size_t size = static_cast<size_t>(pptr() - pbase());
  setp(data_, data_ + sizeof data_);
  if (!error_.empty()) return false;
  if (temporary_ != nullptr) {
    try {
      temporary_->write(from, size);
    } catch (const ToolError& e) {
      error_ = e.what();
    }
    return error_.empty();
  }
  while (size > 0) {
    const ssize_t n = ::write(fd_, from, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error_ = std::strerror(n < 0 ? errno : EIO);
      return false;
    }
    from += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

StreamedOutput::Buffer::int_type StreamedOutput::Buffer::overflow(int_type c) {
  if (!drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

int StreamedOutput::Buffer::sync() {
  return drain() ? 0 : -1;
}

StreamedOutput::StreamedOutput(const std::string& path, bool force)
    : path_(path), force_(force), stream_(&buffer_) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    // Opened without O_CREAT or O_TRUNC: if a regular file took the device's place meanwhile,
    // it is refused below, never emptied.
    device_fd_ = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (device_fd_ < 0) {
      const int error = errno;
      throw ToolError(path + ": cannot open for writing: " + std::strerror(error));
    }
    if (::fstat(device_fd_, &st) != 0 || S_ISREG(st.st_mode)) {
      ::close(device_fd_);
      throw ToolError(path + ": became a regular file while it was opened; run again");
    }
    buffer_.attach(device_fd_, nullptr);
    return;
  }
  if (!force && ::lstat(path.c_str(), &st) == 0)
    throw ToolError("output " + path + " already exists; pass --force to overwrite it");
  temporary_ = std::make_unique<TemporaryFile>(path);
  buffer_.attach(-1, temporary_.get());
}

StreamedOutput::~StreamedOutput() {
  if (device_fd_ >= 0) ::close(device_fd_);
}

void StreamedOutput::commit() {
  stream_.flush();
  if (!buffer_.error().empty() || !stream_)
    throw ToolError(path_ + ": write failed: " +
                    (buffer_.error().empty() ? std::string("stream error") : buffer_.error()));
  if (temporary_ != nullptr) {
    temporary_->commit(force_);
    temporary_.reset();
    return;
  }
  const int fd = device_fd_;
  device_fd_ = -1;
  if (::close(fd) != 0) {
    const int error = errno;
    throw ToolError(path_ + ": write failed: " + std::strerror(error));
  }
}

}  // namespace flipnet::tools

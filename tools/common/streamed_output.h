// An output written while the tool runs (flipnet-replay's actions, row by row), with the
// guarantees of write_file_atomically: a regular file is written to a TemporaryFile beside it and
// moved into place by commit(), never replacing an existing file without `force`; a failed or
// interrupted run leaves neither the output nor the temporary, and touches no other file. A path
// that is a device or a pipe (/dev/null, a FIFO, /dev/stdout) is written in place, since renaming
// a file over it would replace the device.
#pragma once

#include <memory>
#include <ostream>
#include <streambuf>
#include <string>

#include "tools/common/temporary_file.h"

namespace flipnet::tools {

class StreamedOutput {
 public:
  // Throws ToolError naming `path` if it cannot be created or opened.
  StreamedOutput(const std::string& path, bool force);
  ~StreamedOutput();  // without commit(): the temporary is removed
  StreamedOutput(const StreamedOutput&) = delete;
  StreamedOutput& operator=(const StreamedOutput&) = delete;

  std::ostream& stream() { return stream_; }

  // Writes what is buffered and moves the file into place. Throws ToolError on a write error.
  void commit();

 private:
  // A buffer in front of a file descriptor; the first write error is kept for commit().
  class Buffer : public std::streambuf {
   public:
    Buffer();
    void attach(int fd, TemporaryFile* temporary);
    const std::string& error() const { return error_; }

   protected:
    int_type overflow(int_type c) override;
    int sync() override;

   private:
    bool drain();

    int fd_ = -1;
    TemporaryFile* temporary_ = nullptr;
    std::string error_;  // "" while every write succeeded
    char data_[1 << 16];
  };

  std::string path_;
  bool force_;
  std::unique_ptr<TemporaryFile> temporary_;  // null when written in place
  int device_fd_ = -1;
  Buffer buffer_;
  std::ostream stream_;
};

}  // namespace flipnet::tools

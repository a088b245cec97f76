// The file an output is written to before it is moved into place, beside the output so that the
// move is a rename within one file system. Every tool's output goes through it
// (write_file_atomically, StreamedOutput): it is created under a fresh random name, exclusively and
// without following links, so no existing file or link is ever opened, truncated or removed; it is
// removed when the writer fails, and by a signal handler if SIGINT, SIGTERM or SIGHUP ends the tool
// meanwhile.
#pragma once

#include <cstddef>
#include <string>

namespace flipnet::tools {

class TemporaryFile {
 public:
  // Creates OUTPUT.tmp-XXXXXXXXXXXX (mode 0600) and registers it for removal on a signal. Throws
  // ToolError naming `output`.
  explicit TemporaryFile(const std::string& output);
  ~TemporaryFile();  // removes the file unless commit() moved it into place
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::string& path() const { return path_; }

  // Appends `size` bytes. Throws ToolError naming the temporary file.
  void write(const void* data, size_t size);

  // Makes it 0644, flushes it to disk and moves it onto `output_`: with `force` by rename()
  // (replacing a file there), without by link(), which fails if `output_` exists, so a file
  // created there meanwhile is never replaced. The temporary name is gone either way. Throws
  // ToolError.
  void commit(bool force);

 private:
  void remove();

  std::string output_;
  std::string path_;
  int fd_ = -1;
  int slot_ = -1;  // its place in the signal handler's list; -1 once removed or moved
};

}  // namespace flipnet::tools

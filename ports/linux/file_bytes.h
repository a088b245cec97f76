// Reads a whole file into 16-byte aligned memory owned by FileBytes, as blobs need. Used once at
// start; never on the control path.
#pragma once

#include <cstddef>
#include <cstdint>

#include "runtime/span.h"

namespace flipnet::linux_port {

class FileBytes {
 public:
  FileBytes() = default;
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  ~FileBytes();

  // On failure returns false and writes "PATH: reason" into `error`.
  bool read(const char* path, char* error, size_t error_size);

  ByteSpan bytes() const { return ByteSpan(data_, size_); }

 private:
  uint8_t* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace flipnet::linux_port

// A byte buffer whose start is aligned to blob::kBlobAlignment, as BlobView::open requires
// (std::vector<uint8_t> promises no alignment).
#pragma once

#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <vector>

#include "runtime/blob_format.h"
#include "runtime/span.h"

namespace flipnet::tools {

class AlignedBytes {
 public:
  explicit AlignedBytes(const std::vector<uint8_t>& bytes)
      : AlignedBytes(bytes.data(), bytes.size()) {}
  AlignedBytes(const uint8_t* data, size_t size)
      : data_(static_cast<uint8_t*>(
            ::operator new (size == 0 ? 1 : size, std::align_val_t{blob::kBlobAlignment}))),
        size_(size) {
    if (size > 0 && data != nullptr) std::memcpy(data_.get(), data, size);
    if (size > 0 && data == nullptr) std::memset(data_.get(), 0, size);
  }

  explicit AlignedBytes(size_t size) : AlignedBytes(nullptr, size) {}  // zero-filled

  ByteSpan span() const { return ByteSpan(data_.get(), size_); }
  MutableByteSpan mutable_span() { return MutableByteSpan(data_.get(), size_); }
  const uint8_t* data() const { return data_.get(); }
  size_t size() const { return size_; }

 private:
  struct Free {
    void operator()(uint8_t* p) const {
      ::operator delete (p, std::align_val_t{blob::kBlobAlignment});
    }
  };
  std::unique_ptr<uint8_t, Free> data_;
  size_t size_;
};

}  // namespace flipnet::tools

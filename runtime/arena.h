// A bump allocator over the caller's arena. The same carving code runs twice: once measuring
// (no memory, it only adds up sizes) to report arena_bytes(), once for real in init(), so the
// reported size and the real layout can never disagree.
#pragma once

#include <cstddef>
#include <cstdint>

#include "runtime/span.h"

namespace flipnet {

class Arena {
 public:
  static constexpr size_t kAlignment = 16;

  static Arena measuring() { return Arena(nullptr, SIZE_MAX); }
  explicit Arena(MutableByteSpan memory) : Arena(memory.data, memory.size) {}

  // `count` objects of T, 16-byte aligned, uninitialised; nullptr when measuring or out of room.
  template <typename T>
  T* allocate(size_t count) {
    return static_cast<T*>(allocate_bytes(count * sizeof(T)));
  }
  void* allocate_bytes(size_t bytes) {
    const size_t start = (used_ + kAlignment - 1) & ~(kAlignment - 1);
    const size_t rounded = (bytes + kAlignment - 1) & ~(kAlignment - 1);
    if (start > capacity_ || rounded > capacity_ - start) {
      overflowed_ = true;
      used_ = capacity_;
      return nullptr;
    }
    used_ = start + rounded;
    return base_ == nullptr ? nullptr : base_ + start;
  }
  MutableByteSpan allocate_span(size_t bytes) {
    uint8_t* p = static_cast<uint8_t*>(allocate_bytes(bytes));
    return MutableByteSpan(p, p == nullptr ? 0 : bytes);
  }

  size_t used() const { return used_; }
  bool overflowed() const { return overflowed_; }
  bool is_measuring() const { return base_ == nullptr; }

 private:
  Arena(uint8_t* base, size_t capacity) : base_(base), capacity_(capacity) {}
  uint8_t* base_;
  size_t capacity_;
  size_t used_ = 0;
  bool overflowed_ = false;
};

}  // namespace flipnet

// What every fuzz target shares: the bytes copied into storage the code under test may demand
// (16-byte aligned, as BlobView::open and the arena do), with the slack after the end poisoned
// under AddressSanitizer, so a read one byte past the input is a report, not luck.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>

#if defined(__SANITIZE_ADDRESS__)
#define FLIPNET_FUZZ_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FLIPNET_FUZZ_ASAN 1
#endif
#endif
#ifdef FLIPNET_FUZZ_ASAN
#include <sanitizer/asan_interface.h>
#endif

namespace flipnet::testing {

class AlignedInput {
 public:
  AlignedInput(const uint8_t* data, size_t size)
      : size_(size), storage_(new uint8_t[size + kAlignment * 2]) {
    const auto address = reinterpret_cast<uintptr_t>(storage_.get());
    data_ = storage_.get() + (kAlignment - address % kAlignment) % kAlignment;
    if (size > 0) std::memcpy(data_, data, size);
#ifdef FLIPNET_FUZZ_ASAN
    ASAN_POISON_MEMORY_REGION(data_ + size, kAlignment);
#endif
  }
  ~AlignedInput() {
#ifdef FLIPNET_FUZZ_ASAN
    ASAN_UNPOISON_MEMORY_REGION(data_ + size_, kAlignment);
#endif
  }
  AlignedInput(const AlignedInput&) = delete;
  AlignedInput& operator=(const AlignedInput&) = delete;

  uint8_t* data() {
    return data_;
  }
  size_t size() const {
    return size_;
  }

 private:
  static constexpr size_t kAlignment = 16;
  size_t size_;
  std::unique_ptr<uint8_t[]> storage_;
  uint8_t* data_ = nullptr;
};

// Takes values off the front of the input; past the end it gives zeros, so every input is a
// whole program of calls.
class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool empty() const { return used_ >= size_; }
  uint8_t byte() { return used_ < size_ ? data_[used_++] : 0; }
  void bytes(void* out, size_t count) {
    auto* to = static_cast<uint8_t*>(out);
    for (size_t i = 0; i < count; ++i) to[i] = byte();
  }
  template <typename T>
  T value() {
    T v;
    bytes(&v, sizeof v);
    return v;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t used_ = 0;
};

// A property the code under test promised and broke: abort, which libFuzzer and the replay
// tests report as a crash with this input.
[[noreturn]] void property_failed(const char* what);

}  // namespace flipnet::testing

#define FLIPNET_FUZZ_REQUIRE(condition) \
  ((condition) ? (void)0 : ::flipnet::testing::property_failed(#condition " at " __FILE__))

// A pointer and a length: the runtime's only way to hand memory across an API (C++17 has no
// std::span). It never owns what it points at.
#pragma once

#include <cstddef>
#include <cstdint>

namespace flipnet {

template <typename T>
struct Span {
  T* data = nullptr;
  size_t size = 0;

  constexpr Span() = default;
  constexpr Span(T* pointer, size_t count) : data(pointer), size(count) {}
  constexpr T& operator[](size_t i) const { return data[i]; }
  constexpr T* begin() const { return data; }
  constexpr T* end() const { return data + size; }
  constexpr bool empty() const { return size == 0; }
};

using ByteSpan = Span<const uint8_t>;
using MutableByteSpan = Span<uint8_t>;

}  // namespace flipnet

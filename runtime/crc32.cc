#include "runtime/crc32.h"

#include "runtime/blob_format.h"

namespace flipnet {
namespace {

struct Crc32Table {
  uint32_t entries[256];
  constexpr Crc32Table() : entries() {
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
      entries[i] = c;
    }
  }
};
constexpr Crc32Table kTable{};

}  // namespace

uint32_t crc32_update(uint32_t crc, const uint8_t* data, size_t size) {
  uint32_t c = ~crc;
  for (size_t i = 0; i < size; ++i) c = kTable.entries[(c ^ data[i]) & 0xFFu] ^ (c >> 8);
  return ~c;
}

uint32_t blob_checksum(const uint8_t* blob, size_t size) {
  static const uint8_t kZeros[4] = {0, 0, 0, 0};
  constexpr size_t kField = blob::kCrcFieldOffset;
  uint32_t crc = crc32_update(0, blob, kField);
  crc = crc32_update(crc, kZeros, sizeof kZeros);
  return crc32_update(crc, blob + kField + sizeof kZeros, size - kField - sizeof kZeros);
}

}  // namespace flipnet

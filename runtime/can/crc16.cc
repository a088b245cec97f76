#include "runtime/can/crc16.h"

namespace flipnet::can {
namespace {

// Computed by the compiler, so there is no committed table to get wrong.
struct Crc16Table {
  uint16_t entries[256];
  constexpr Crc16Table() : entries() {
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i << 8;
      for (int k = 0; k < 8; ++k) c = (c & 0x8000u) ? ((c << 1) ^ 0x1021u) : (c << 1);
      entries[i] = static_cast<uint16_t>(c & 0xFFFFu);
    }
  }
};
constexpr Crc16Table kTable{};
static_assert(kTable.entries[1] == 0x1021 && kTable.entries[255] == 0x1EF0, "CRC-16 table");

}  // namespace

uint16_t crc16_ccitt_false_update(uint16_t crc, const uint8_t* data, size_t size) {
  uint32_t c = crc;
  for (size_t i = 0; i < size; ++i) {
    c = ((c << 8) ^ kTable.entries[((c >> 8) ^ data[i]) & 0xFFu]) & 0xFFFFu;
  }
  return static_cast<uint16_t>(c);
}

uint16_t crc16_ccitt_false_table_entry(uint8_t index) {
  return kTable.entries[index];
}

}  // namespace flipnet::can

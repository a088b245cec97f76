#include <catch2/catch.hpp>

#include "runtime/can/crc16.h"

using namespace flipnet::can;

namespace {
// Bit by bit, MSB first, straight from the definition: the table is proven against this.
uint16_t bitwise_crc(uint16_t crc, const uint8_t* data, size_t size) {
  for (size_t i = 0; i < size; ++i) {
    crc = static_cast<uint16_t>(crc ^ (data[i] << 8));
    for (int k = 0; k < 8; ++k) {
      crc = (crc & 0x8000u) ? static_cast<uint16_t>((crc << 1) ^ 0x1021u)
                            : static_cast<uint16_t>(crc << 1);
    }
  }
  return crc;
}
}  // namespace

TEST_CASE("CRC-16/CCITT-FALSE gives the published check value and streams in pieces", "[crc16]") {
  const auto* text = reinterpret_cast<const uint8_t*>("123456789");
  CHECK(crc16_ccitt_false(text, 9) == 0x29B1);
  const uint16_t first = crc16_ccitt_false(text, 4);
  CHECK(crc16_ccitt_false_update(first, text + 4, 5) == 0x29B1);
  CHECK(crc16_ccitt_false(text, 0) == 0xFFFF);
  // cantools' E2E vector (docs/can-codec.md): bytes 11 22 then DataID 0x0141 low, high -> 12201.
  const uint8_t e2e[4] = {0x11, 0x22, 0x41, 0x01};
  CHECK(crc16_ccitt_false(e2e, 4) == 12201);
}

TEST_CASE("the compile-time table equals the bitwise CRC of every byte", "[crc16]") {
  for (uint32_t i = 0; i < 256; ++i) {
    const uint8_t byte = static_cast<uint8_t>(i);
    // Entry i is the register after shifting i through it from zero.
    CHECK(crc16_ccitt_false_table_entry(byte) == bitwise_crc(0, &byte, 1));
  }
  uint8_t data[300];
  for (uint32_t i = 0; i < 300; ++i) data[i] = static_cast<uint8_t>(i * 37 + 11);
  CHECK(crc16_ccitt_false(data, 300) == bitwise_crc(0xFFFF, data, 300));
}

// CRC-16/CCITT-FALSE, AUTOSAR's Crc_CalculateCRC16 and the CRC of E2E Profile 05: polynomial
// 0x1021, init 0xFFFF, no reflection, no final xor; check value "123456789" -> 0x29B1.
#pragma once

#include <cstddef>
#include <cstdint>

namespace flipnet::can {

constexpr uint16_t kCrc16Init = 0xFFFF;

// Feed bytes in pieces: start from kCrc16Init; with no final xor, the running value is the CRC.
uint16_t crc16_ccitt_false_update(uint16_t crc, const uint8_t* data, size_t size);

inline uint16_t crc16_ccitt_false(const uint8_t* data, size_t size) {
  return crc16_ccitt_false_update(kCrc16Init, data, size);
}

// Table entry i: the CRC register after shifting byte i through it MSB first, exposed so a test
// can compare it against a bitwise computation.
uint16_t crc16_ccitt_false_table_entry(uint8_t index);

}  // namespace flipnet::can

#include <catch2/catch.hpp>

#include <cstring>

#include "runtime/crc32.h"

TEST_CASE("CRC-32 gives the published check value and streams in pieces", "[crc32]") {
  const char* text = "123456789";
  const auto* bytes = reinterpret_cast<const uint8_t*>(text);
  CHECK(flipnet::crc32_update(0, bytes, 9) == 0xCBF43926u);
  const uint32_t first = flipnet::crc32_update(0, bytes, 4);
  CHECK(flipnet::crc32_update(first, bytes + 4, 5) == 0xCBF43926u);
  CHECK(flipnet::crc32_update(0, bytes, 0) == 0u);
}

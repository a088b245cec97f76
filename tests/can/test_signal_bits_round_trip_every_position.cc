// Every start bit and length that fit an 8-byte and a 64-byte payload, both byte orders, with raw
// values at the extremes: write then read gives the value back, the payload equals a bit-by-bit
// model written from docs/can-codec.md's rules (Intel: bit i at start + i; Motorola: from the MSB
// at start, next = b - 1 unless b % 8 == 0, then b + 15), and no bit outside the signal changes.
#include <catch2/catch.hpp>

#include <cstring>
#include <random>
#include <vector>

#include "runtime/can/signal_bits.h"
#include "tests/can/make_signal.h"

using namespace flipnet::can;
using flipnet::testing::kIntel;
using flipnet::testing::kMotorola;
using flipnet::testing::make_signal;

namespace {

// The absolute payload bit (8 * byte + bit, bit 0 = LSB) of each signal bit, LSB first.
std::vector<uint32_t> model_positions(uint32_t start, uint32_t length, ByteOrder order) {
  std::vector<uint32_t> msb_first;
  uint32_t b = start;
  for (uint32_t i = 0; i < length; ++i) {
    if (order == ByteOrder::kIntel) {
      msb_first.insert(msb_first.begin(), start + i);
    } else {
      msb_first.push_back(b);
      b = (b % 8 != 0) ? b - 1 : b + 15;
    }
  }
  return std::vector<uint32_t>(msb_first.rbegin(), msb_first.rend());
}

bool model_fits(uint32_t start, uint32_t length, ByteOrder order, uint32_t bytes) {
  const std::vector<uint32_t> bits = model_positions(start, length, order);
  for (uint32_t b : bits) {
    if (b >= 8 * bytes) return false;
  }
  return true;
}

void model_write(std::vector<uint8_t>& payload, const std::vector<uint32_t>& positions,
                 uint64_t bits) {
  for (size_t i = 0; i < positions.size(); ++i) {
    const uint32_t b = positions[i];
    const uint8_t mask = static_cast<uint8_t>(1u << (b % 8));
    if ((bits >> i) & 1u) {
      payload[b / 8] = static_cast<uint8_t>(payload[b / 8] | mask);
    } else {
      payload[b / 8] = static_cast<uint8_t>(payload[b / 8] & ~mask);
    }
  }
}

std::vector<uint64_t> extreme_values(uint32_t length) {
  const uint64_t mask = low_bits_mask(length);
  const uint64_t msb = uint64_t{1} << (length - 1);
  return {0,
          mask,
          1,
          msb,
          mask & ~msb,  // signed maximum
          mask ^ 1,     // all but the LSB
          0x5555555555555555u & mask,
          0xAAAAAAAAAAAAAAAAu & mask,
          0x0123456789ABCDEFu & mask};
}

void round_trip_all(uint32_t bytes) {
  std::mt19937_64 rng(bytes);
  uint64_t cases = 0, failures = 0, refused = 0;
  for (ByteOrder order : {ByteOrder::kIntel, ByteOrder::kMotorola}) {
    for (uint32_t start = 0; start < 8 * bytes; ++start) {
      for (uint32_t length = 1; length <= 64; ++length) {
        const SignalLayout s = make_signal(start, length, order, false);
        const bool fits = model_fits(start, length, order, bytes);
        std::vector<uint8_t> background(bytes);
        for (uint8_t& v : background) v = static_cast<uint8_t>(rng());
        std::vector<uint8_t> payload = background;
        if (!fits) {
          // Refused, and nothing written.
          failures += write_signal_bits(s, 0, {payload.data(), bytes}).ok() ? 1 : 0;
          failures += payload == background ? 0 : 1;
          ++refused;
          continue;
        }
        const std::vector<uint32_t> positions = model_positions(start, length, order);
        for (uint64_t value : extreme_values(length)) {
          ++cases;
          payload = background;
          std::vector<uint8_t> expected = background;
          model_write(expected, positions, value);
          // Bits above the signal's length are ignored.
          const uint64_t noisy = value | ~low_bits_mask(length);
          bool ok = write_signal_bits(s, noisy, {payload.data(), bytes}).ok();
          uint64_t back = ~value;
          ok = ok && read_signal_bits(s, {payload.data(), bytes}, &back).ok();
          if (!ok || back != value || payload != expected) {
            if (failures < 5) {
              FAIL_CHECK("start " << start << " length " << length << " order " << int(order)
                                  << " value " << value);
            }
            ++failures;
          }
        }
      }
    }
  }
  INFO(cases << " round trips, " << refused << " refused placements, payload " << bytes);
  CHECK(failures == 0);
  CHECK(cases > 0);
}

}  // namespace

TEST_CASE("every fitting start bit and length of an 8-byte payload round-trips", "[bits]") {
  round_trip_all(8);
}

TEST_CASE("every fitting start bit and length of a 64-byte payload round-trips", "[bits]") {
  round_trip_all(64);
}

TEST_CASE("sign extension from the signal's top bit", "[bits]") {
  CHECK(sign_extend(0x801, 12) == -2047);
  CHECK(sign_extend(0x7FF, 12) == 2047);
  CHECK(sign_extend(0x800, 12) == -2048);
  CHECK(sign_extend(0xFFF, 12) == -1);
  CHECK(sign_extend(1, 1) == -1);
  CHECK(sign_extend(0, 1) == 0);
  CHECK(sign_extend(0xF801, 12) == -2047);  // bits above the length are ignored
  CHECK(sign_extend(0x8000000000000000u, 64) == INT64_MIN);
  CHECK(sign_extend(0x7FFFFFFFFFFFFFFFu, 64) == INT64_MAX);
  CHECK(sign_extend(0xFFFFFFFFFFFFFFFFu, 64) == -1);
  CHECK(sign_extend(0x80000000u, 32) == INT32_MIN);
}

TEST_CASE("signals written side by side leave each other intact", "[bits]") {
  uint8_t payload[8];
  std::memset(payload, 0xFF, sizeof payload);
  // Motorola 0|12: MSB at bit 0 of byte 0, then all of byte 1, then bits 7..5 of byte 2. An Intel
  // 28|8 beside it (byte 3 bits 4..7, byte 4 bits 0..3) does not disturb it.
  const SignalLayout moto = make_signal(0, 12, kMotorola, false);
  REQUIRE(write_signal_bits(moto, 0, {payload, 8}).ok());
  const uint8_t after_moto[8] = {0xFE, 0x00, 0x1F, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  CHECK(std::memcmp(payload, after_moto, 8) == 0);
  const SignalLayout intel = make_signal(28, 8, kIntel, false);
  REQUIRE(write_signal_bits(intel, 0x5A, {payload, 8}).ok());
  const uint8_t after_intel[8] = {0xFE, 0x00, 0x1F, 0xAF, 0xF5, 0xFF, 0xFF, 0xFF};
  CHECK(std::memcmp(payload, after_intel, 8) == 0);
  uint64_t bits = 1;
  REQUIRE(read_signal_bits(moto, {payload, 8}, &bits).ok());
  CHECK(bits == 0);
}

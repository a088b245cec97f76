// The bit-layout reference vectors of docs/can-codec.md, the first being cantools' own
// expectation for motohawk.dbc, encoded into a zeroed payload and decoded back.
#include <catch2/catch.hpp>

#include <array>

#include "runtime/can/signal_codec.h"
#include "tests/can/make_signal.h"

using namespace flipnet::can;
using flipnet::testing::kIntel;
using flipnet::testing::kMotorola;
using flipnet::testing::make_signal;
using Payload = std::array<uint8_t, 8>;

namespace {

struct Assignment {
  SignalLayout signal;
  double physical;
};

template <size_t N>
void check_vector(const Assignment (&signals)[N], const Payload& expected) {
  Payload payload{};
  for (const Assignment& a : signals) {
    bool clamped = true;
    REQUIRE(encode_signal(a.signal, a.physical, {payload.data(), payload.size()}, &clamped).ok());
    CHECK_FALSE(clamped);
  }
  CHECK(payload == expected);
  for (const Assignment& a : signals) {
    double physical = -1.0;
    REQUIRE(decode_signal(a.signal, {expected.data(), expected.size()}, &physical).ok());
    CHECK(physical == Approx(a.physical).margin(1e-9));
  }
}

// motohawk.dbc: SG_ Temperature : 0|12@0- (0.01,250) [229.52|270.47], AverageRadius : 6|6@0+
// (0.1,0) [0|5], Enable : 7|1@0+ (1,0) [0|0].
const SignalLayout kTemperature = make_signal(0, 12, kMotorola, true, 0.01, 250, 229.52, 270.47);
const SignalLayout kAverageRadius = make_signal(6, 6, kMotorola, false, 0.1, 0, 0, 5);
const SignalLayout kEnable = make_signal(7, 1, kMotorola, false);

}  // namespace

TEST_CASE("motohawk ExampleMessage: cantools' expected bytes", "[golden]") {
  const Assignment signals[] = {{kTemperature, 250.55}, {kAverageRadius, 3.2}, {kEnable, 1}};
  check_vector(signals, {0xC0, 0x06, 0xE0, 0x00, 0x00, 0x00, 0x00, 0x00});
}

TEST_CASE("motohawk Temperature 229.53 is raw -2047 = 0x801", "[golden]") {
  const Assignment signals[] = {{kTemperature, 229.53}, {kAverageRadius, 0}, {kEnable, 0}};
  check_vector(signals, {0x01, 0x00, 0x20, 0x00, 0x00, 0x00, 0x00, 0x00});
  uint8_t payload[8] = {0x01, 0x00, 0x20, 0, 0, 0, 0, 0};
  double value = 0;
  REQUIRE(decode_signal(kTemperature, {payload, 8}, &value).ok());
  CHECK(value == Approx(250 - 2047 * 0.01));
}

TEST_CASE("Motorola 7|16 and 3|12 put the LSB at bit 8", "[golden]") {
  const Assignment wide[] = {{make_signal(7, 16, kMotorola, false), 0x1234}};
  check_vector(wide, {0x12, 0x34, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00});
  const Assignment narrow[] = {{make_signal(3, 12, kMotorola, false), 0xABC}};
  check_vector(narrow, {0x0A, 0xBC, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00});
}

TEST_CASE("Intel 4|12 starts at bit 4 of byte 0", "[golden]") {
  const Assignment signals[] = {{make_signal(4, 12, kIntel, false), 0xABC}};
  check_vector(signals, {0xC0, 0xAB, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00});
}

// Physical <-> raw: half-away-from-zero rounding at ±x.5, clamping at [min, max] and at the raw
// range with the clamp reported, NaN refused, ±infinity clamped, floats reinterpreted bit-exactly.
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>

#include "runtime/can/signal_bits.h"
#include "runtime/can/signal_codec.h"
#include "runtime/can/signal_scaling.h"
#include "tests/can/make_signal.h"

using namespace flipnet::can;
using flipnet::ErrorCode;
using flipnet::testing::kIntel;
using flipnet::testing::kMotorola;
using flipnet::testing::make_signal;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Encoded {
  uint64_t bits;
  bool clamped;
};

Encoded encode(const SignalLayout& s, double physical) {
  Encoded e{0xDEAD, true};
  REQUIRE(physical_to_raw(s, physical, &e.bits, &e.clamped).ok());
  return e;
}

// The raw integer an encode produced, sign-extended for signed signals.
int64_t raw_of(const SignalLayout& s, const Encoded& e) {
  return s.is_signed ? sign_extend(e.bits, s.length) : static_cast<int64_t>(e.bits);
}

uint64_t float_bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
uint64_t double_bits(double d) {
  uint64_t u;
  std::memcpy(&u, &d, 8);
  return u;
}

}  // namespace

TEST_CASE("rounding is half away from zero (note: factor 2, phys ±5, 7)", "[scaling]") {
  const SignalLayout s = make_signal(0, 8, kIntel, true, 2.0, 0.0);
  struct {
    double physical;
    int64_t raw;
  } const vectors[] = {
      {5, 3},   {-5, -3},   {7, 4},   {-7, -4},  // 2.5, -2.5, 3.5, -3.5: away from zero
      {3, 2},   {-3, -2},   {1, 1},   {-1, -1},  // 1.5, -1.5, 0.5, -0.5
      {4.9, 2}, {-4.9, -2}, {5.1, 3}, {0, 0},    // not halves: nearest
  };
  for (const auto& v : vectors) {
    INFO("physical " << v.physical);
    const Encoded e = encode(s, v.physical);
    CHECK(raw_of(s, e) == v.raw);
    CHECK_FALSE(e.clamped);
  }
  // Unit factor, with an offset: raw = phys - offset.
  const SignalLayout unit = make_signal(0, 16, kMotorola, true, 1.0, -40.0);
  CHECK(raw_of(unit, encode(unit, -39.5)) == 1);   // 0.5 -> 1
  CHECK(raw_of(unit, encode(unit, -40.5)) == -1);  // -0.5 -> -1
  CHECK(raw_of(unit, encode(unit, -37.5)) == 3);   // 2.5 -> 3 (half to even would give 2)
  CHECK(raw_of(unit, encode(unit, -42.5)) == -3);
}

TEST_CASE("decode is raw * factor + offset in double", "[scaling]") {
  const SignalLayout s = make_signal(0, 12, kMotorola, true, 0.01, 250);
  CHECK(raw_to_physical(s, 0x801) == Approx(229.53));
  CHECK(raw_to_physical(s, 0x7FF) == Approx(270.47));
  const SignalLayout u64 = make_signal(0, 64, kIntel, false);
  CHECK(raw_to_physical(u64, ~uint64_t{0}) == 18446744073709551615.0);
  const SignalLayout s64 = make_signal(0, 64, kIntel, true, 0.5, 1);
  CHECK(raw_to_physical(s64, uint64_t{1} << 63) == -4611686018427387904.0 + 1);
  const SignalLayout negative = make_signal(0, 8, kIntel, false, -0.5, 10);
  CHECK(raw_to_physical(negative, 4) == 8.0);
  CHECK(raw_of(negative, encode(negative, 8.0)) == 4);
}

TEST_CASE("values beyond [min, max] clamp to the nearest end and say so", "[scaling]") {
  const SignalLayout s = make_signal(0, 8, kIntel, false, 1, 0, 10, 200);
  CHECK(raw_of(s, encode(s, 250)) == 200);
  CHECK(encode(s, 250).clamped);
  CHECK(raw_of(s, encode(s, 5)) == 10);
  CHECK(encode(s, 5).clamped);
  CHECK(raw_of(s, encode(s, 200)) == 200);
  CHECK_FALSE(encode(s, 200).clamped);
  CHECK_FALSE(encode(s, 10).clamped);
  CHECK_FALSE(encode(s, 200.0000001).clamped);  // within 1e-6 of a step: noise, not a clamp
  CHECK(encode(s, 200.4).clamped);              // outside the range even if it rounds inside
  CHECK(raw_of(s, encode(s, 200.4)) == 200);
  CHECK(raw_of(s, encode(s, kInf)) == 200);
  CHECK(raw_of(s, encode(s, -kInf)) == 10);
  CHECK(encode(s, -kInf).clamped);
}

TEST_CASE("a range that is not a multiple of the factor never decodes outside itself",
          "[scaling]") {
  // factor 0.1, range [-0.05, 0.25]: raw -1 would decode to -0.1 and raw 3 to 0.3, both outside.
  const SignalLayout s = make_signal(0, 8, kIntel, true, 0.1, 0, -0.05, 0.25);
  for (int i = -2000; i <= 2000; ++i) {
    const double physical = i * 0.001;
    const Encoded e = encode(s, physical);
    const double back = raw_to_physical(s, e.bits);
    INFO("physical " << physical << " decodes to " << back);
    CHECK(back >= -0.05 - 1e-12);
    CHECK(back <= 0.25 + 1e-12);
    const bool outside = physical < -0.05 - 1e-7 || physical > 0.25 + 1e-7;
    CHECK(e.clamped == outside);
    if (!outside && physical > -0.05 + 0.05 && physical < 0.25 - 0.05) {
      CHECK(std::fabs(back - physical) <= 0.05 + 1e-12);  // inside: plain rounding
    }
  }
}

TEST_CASE("the raw integer range clamps too: an actuator command never wraps", "[scaling]") {
  const SignalLayout u8 = make_signal(0, 8, kIntel, false);
  CHECK(raw_of(u8, encode(u8, 300)) == 255);  // not 300 & 0xFF = 44
  CHECK(encode(u8, 300).clamped);
  CHECK(raw_of(u8, encode(u8, -1)) == 0);
  CHECK(encode(u8, -1).clamped);
  CHECK(raw_of(u8, encode(u8, 255)) == 255);
  CHECK_FALSE(encode(u8, 255).clamped);
  CHECK(raw_of(u8, encode(u8, 255.5)) == 255);  // rounds to 256: clamped
  CHECK(encode(u8, 255.5).clamped);
  CHECK(raw_of(u8, encode(u8, -0.4)) == 0);  // rounds to 0, but was below it: reported
  CHECK(encode(u8, -0.4).clamped);
  CHECK_FALSE(encode(u8, -0.0000001).clamped);  // within the tolerance
  CHECK(raw_of(u8, encode(u8, kInf)) == 255);
  CHECK(raw_of(u8, encode(u8, -kInf)) == 0);
  // A DBC range wider than the bits: the bits win.
  const SignalLayout wide = make_signal(0, 8, kIntel, false, 1, 0, 0, 300);
  CHECK(raw_of(wide, encode(wide, 280)) == 255);
  CHECK(encode(wide, 280).clamped);

  const SignalLayout s8 = make_signal(0, 8, kIntel, true);
  CHECK(raw_of(s8, encode(s8, 128)) == 127);
  CHECK(raw_of(s8, encode(s8, -129)) == -128);
  CHECK(encode(s8, -128).bits == 0x80);
  CHECK_FALSE(encode(s8, -128).clamped);
  CHECK(encode(s8, -129).clamped);
  CHECK(raw_of(s8, encode(s8, -kInf)) == -128);

  const SignalLayout s1 = make_signal(0, 1, kIntel, true);
  CHECK(raw_of(s1, encode(s1, 1)) == 0);
  CHECK(encode(s1, 1).clamped);
  CHECK(raw_of(s1, encode(s1, -1)) == -1);

  const SignalLayout s64 = make_signal(0, 64, kIntel, true);
  CHECK(encode(s64, 1e30).bits == 0x7FFFFFFFFFFFFFFFu);
  CHECK(encode(s64, 1e30).clamped);
  CHECK(encode(s64, -1e30).bits == 0x8000000000000000u);
  CHECK(encode(s64, -9223372036854775808.0).bits == 0x8000000000000000u);
  CHECK_FALSE(encode(s64, -9223372036854775808.0).clamped);
  CHECK(encode(s64, 9223372036854775808.0).bits == 0x7FFFFFFFFFFFFFFFu);  // 2^63: one past
  CHECK(encode(s64, 9223372036854775808.0).clamped);

  const SignalLayout u64 = make_signal(0, 64, kIntel, false);
  CHECK(encode(u64, 18446744073709551616.0).bits == ~uint64_t{0});  // 2^64
  CHECK(encode(u64, 9223372036854775808.0).bits == 0x8000000000000000u);
  CHECK_FALSE(encode(u64, 9223372036854775808.0).clamped);
  CHECK(encode(u64, kInf).bits == ~uint64_t{0});

  const SignalLayout negative = make_signal(0, 8, kIntel, false, -1.0, 0);  // raw = -phys
  CHECK(raw_of(negative, encode(negative, -300)) == 255);
  CHECK(raw_of(negative, encode(negative, 10)) == 0);
  CHECK(encode(negative, 10).clamped);
}

TEST_CASE("NaN is refused and nothing is written", "[scaling]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const SignalLayout s = make_signal(0, 8, kIntel, false);
  uint64_t bits = 7;
  bool clamped = false;
  CHECK(physical_to_raw(s, nan, &bits, &clamped).code == ErrorCode::kValueIsNaN);
  CHECK(bits == 7);
  uint8_t payload[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  CHECK(encode_signal(s, nan, {payload, 8}, &clamped).code == ErrorCode::kValueIsNaN);
  const uint8_t untouched[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  CHECK(std::memcmp(payload, untouched, 8) == 0);
  const SignalLayout f = make_signal(0, 32, kIntel, true, 1, 0, 0, 0, ValueType::kFloat32);
  CHECK(encode_signal(f, nan, {payload, 8}, &clamped).code == ErrorCode::kValueIsNaN);
  CHECK(std::memcmp(payload, untouched, 8) == 0);
  // A signal outside the payload is refused before anything is written too.
  CHECK(encode_signal(make_signal(60, 8, kIntel, false), 1, {payload, 8}, &clamped).code ==
        ErrorCode::kSignalOutsidePayload);
  CHECK(std::memcmp(payload, untouched, 8) == 0);
}

TEST_CASE("float32 and float64 signals carry IEEE bits in the signal's byte order", "[scaling]") {
  const SignalLayout intel32 = make_signal(0, 32, kIntel, true, 1, 0, 0, 0, ValueType::kFloat32);
  const SignalLayout moto32 = make_signal(7, 32, kMotorola, true, 1, 0, 0, 0, ValueType::kFloat32);
  uint8_t payload[8] = {};
  bool clamped = true;
  REQUIRE(encode_signal(intel32, 1.5, {payload, 8}, &clamped).ok());
  REQUIRE(encode_signal(make_signal(39, 32, kMotorola, true, 1, 0, 0, 0, ValueType::kFloat32), 1.5,
                        {payload, 8}, &clamped)
              .ok());
  const uint8_t expected[8] = {0x00, 0x00, 0xC0, 0x3F, 0x3F, 0xC0, 0x00, 0x00};
  CHECK(std::memcmp(payload, expected, 8) == 0);
  CHECK_FALSE(clamped);
  double value = 0;
  REQUIRE(decode_signal(moto32, {expected + 4, 4}, &value).ok());
  CHECK(value == 1.5);

  CHECK(encode(intel32, 0.1).bits == 0x3DCCCCCDu);  // nearest float to 0.1
  CHECK(raw_to_physical(intel32, 0x3DCCCCCDu) == static_cast<double>(0.1f));
  const SignalLayout scaled = make_signal(0, 32, kIntel, true, 0.5, 10, 0, 0, ValueType::kFloat32);
  CHECK(encode(scaled, 11).bits == float_bits(2.0f));
  CHECK(raw_to_physical(scaled, float_bits(2.0f)) == 11.0);
  CHECK(std::isnan(raw_to_physical(intel32, 0x7FC00000u)));  // NaN on the bus is passed on
  CHECK(encode(intel32, 1e300).bits == float_bits(FLT_MAX));
  CHECK(encode(intel32, 1e300).clamped);
  CHECK(encode(intel32, -kInf).bits == float_bits(-FLT_MAX));

  const SignalLayout f64 = make_signal(0, 64, kIntel, true, 1, 0, 0, 0, ValueType::kFloat64);
  const double pi = 3.141592653589793;
  CHECK(encode(f64, pi).bits == 0x400921FB54442D18u);
  CHECK(double_bits(pi) == 0x400921FB54442D18u);
  CHECK(raw_to_physical(f64, 0x400921FB54442D18u) == pi);
  CHECK(encode(f64, kInf).bits == double_bits(DBL_MAX));
  CHECK(encode(f64, kInf).clamped);
  const SignalLayout moto64 = make_signal(7, 64, kMotorola, true, 1, 0, 0, 0, ValueType::kFloat64);
  uint8_t wide[8] = {};
  REQUIRE(encode_signal(moto64, pi, {wide, 8}, &clamped).ok());
  const uint8_t pi_big_endian[8] = {0x40, 0x09, 0x21, 0xFB, 0x54, 0x44, 0x2D, 0x18};
  CHECK(std::memcmp(wide, pi_big_endian, 8) == 0);

  const SignalLayout ranged = make_signal(0, 32, kIntel, true, 1, 0, -1, 1, ValueType::kFloat32);
  CHECK(encode(ranged, kInf).bits == float_bits(1.0f));
  CHECK(encode(ranged, kInf).clamped);
  CHECK(encode(ranged, -2).bits == float_bits(-1.0f));
  CHECK_FALSE(encode(ranged, 0.5).clamped);
}

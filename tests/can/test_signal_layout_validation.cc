#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "runtime/can/signal_layout.h"
#include "tests/can/make_signal.h"

using namespace flipnet::can;
using flipnet::ErrorCode;
using flipnet::testing::kIntel;
using flipnet::testing::kMotorola;
using flipnet::testing::make_signal;

namespace {
ErrorCode code_of(const SignalLayout& s, size_t payload_length = 8) {
  return validate_signal_layout(s, payload_length).code;
}
}  // namespace

TEST_CASE("a signal must fit the payload by the Intel and Motorola fit rules", "[signal_layout]") {
  // Intel: start + length <= 8L.
  CHECK(code_of(make_signal(0, 64, kIntel, false)) == ErrorCode::kOk);
  CHECK(code_of(make_signal(1, 64, kIntel, false)) == ErrorCode::kSignalOutsidePayload);
  CHECK(code_of(make_signal(60, 4, kIntel, false)) == ErrorCode::kOk);
  CHECK(code_of(make_signal(60, 5, kIntel, false)) == ErrorCode::kSignalOutsidePayload);
  // Motorola: n + length <= 8L with n = 8 * (start / 8) + 7 - start % 8.
  CHECK(code_of(make_signal(7, 64, kMotorola, false)) == ErrorCode::kOk);  // n = 0
  CHECK(code_of(make_signal(0, 64, kMotorola, false)) == ErrorCode::kSignalOutsidePayload);
  CHECK(code_of(make_signal(56, 1, kMotorola, false)) == ErrorCode::kOk);  // n = 63
  CHECK(code_of(make_signal(56, 2, kMotorola, false)) == ErrorCode::kSignalOutsidePayload);
  CHECK(code_of(make_signal(63, 8, kMotorola, false)) == ErrorCode::kOk);  // n = 56
  CHECK(code_of(make_signal(64, 1, kIntel, false)) == ErrorCode::kSignalOutsidePayload);
  CHECK(code_of(make_signal(511, 64, kIntel, false), 64) == ErrorCode::kSignalOutsidePayload);
  CHECK(code_of(make_signal(448, 64, kIntel, false), 64) == ErrorCode::kOk);
  CHECK(code_of(make_signal(0, 1, kIntel, false), 0) == ErrorCode::kSignalOutsidePayload);
}

TEST_CASE("payload length, signal length and enums are checked", "[signal_layout]") {
  CHECK(code_of(make_signal(0, 8, kIntel, false), 10) == ErrorCode::kBadPayloadLength);
  CHECK(code_of(make_signal(0, 8, kIntel, false), 65) == ErrorCode::kBadPayloadLength);
  CHECK(code_of(make_signal(0, 8, kIntel, false), 12) == ErrorCode::kOk);
  CHECK(code_of(make_signal(0, 0, kIntel, false)) == ErrorCode::kBadSignalLength);
  CHECK(code_of(make_signal(0, 65, kIntel, false), 64) == ErrorCode::kBadSignalLength);
  CHECK(code_of(make_signal(0, 16, kIntel, true, 1, 0, 0, 0, ValueType::kFloat32)) ==
        ErrorCode::kBadSignalLength);
  CHECK(code_of(make_signal(0, 32, kIntel, true, 1, 0, 0, 0, ValueType::kFloat32)) ==
        ErrorCode::kOk);
  CHECK(code_of(make_signal(0, 32, kIntel, true, 1, 0, 0, 0, ValueType::kFloat64)) ==
        ErrorCode::kBadSignalLength);
  CHECK(code_of(make_signal(0, 64, kIntel, true, 1, 0, 0, 0, ValueType::kFloat64)) ==
        ErrorCode::kOk);
  SignalLayout s = make_signal(0, 8, kIntel, false);
  s.byte_order = 2;
  CHECK(code_of(s) == ErrorCode::kUnknownEnumValue);
  s = make_signal(0, 8, kIntel, false);
  s.value_type = 3;
  CHECK(code_of(s) == ErrorCode::kUnknownEnumValue);
  s = make_signal(0, 8, kIntel, false);
  s.is_signed = 2;
  CHECK(code_of(s) == ErrorCode::kUnknownEnumValue);
  s = make_signal(0, 8, kIntel, false);
  s.reserved[1] = 1;
  CHECK(code_of(s) == ErrorCode::kUnknownEnumValue);
}

TEST_CASE("factor, offset and range must be usable", "[signal_layout]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(code_of(make_signal(0, 8, kIntel, false, 0.0)) == ErrorCode::kBadSignalScaling);
  CHECK(code_of(make_signal(0, 8, kIntel, false, inf)) == ErrorCode::kBadSignalScaling);
  CHECK(code_of(make_signal(0, 8, kIntel, false, nan)) == ErrorCode::kBadSignalScaling);
  CHECK(code_of(make_signal(0, 8, kIntel, false, 1, nan)) == ErrorCode::kBadSignalScaling);
  CHECK(code_of(make_signal(0, 8, kIntel, false, -0.5)) == ErrorCode::kOk);
  CHECK(code_of(make_signal(0, 8, kIntel, false, 1, 0, 5, 1)) == ErrorCode::kBadSignalRange);
  CHECK(code_of(make_signal(0, 8, kIntel, false, 1, 0, 0, inf)) == ErrorCode::kBadSignalRange);
  CHECK(code_of(make_signal(0, 8, kIntel, false, 1, 0, nan, 1)) == ErrorCode::kBadSignalRange);
  // A range narrower than one step between raw values, or beside the raw range, holds no value.
  CHECK(code_of(make_signal(0, 8, kIntel, false, 2, 0, 5, 5)) == ErrorCode::kBadSignalRange);
  CHECK(code_of(make_signal(0, 8, kIntel, false, 1, 0, -10, -5)) == ErrorCode::kBadSignalRange);
  CHECK(code_of(make_signal(0, 8, kIntel, false, 1, 0, 256, 300)) == ErrorCode::kBadSignalRange);
  // A range wider than the raw range is common in DBC files and allowed.
  CHECK(code_of(make_signal(0, 8, kIntel, false, 1, 0, 0, 300)) == ErrorCode::kOk);
  CHECK(code_of(make_signal(0, 8, kIntel, false, 2, 0, 4, 4)) == ErrorCode::kOk);
  // Float signals have no raw steps: only an ordered finite range is needed.
  CHECK(code_of(make_signal(0, 32, kIntel, true, 1, 0, 0.25, 0.25, ValueType::kFloat32)) ==
        ErrorCode::kOk);
}

TEST_CASE("the blob-facing structures keep their documented layout", "[signal_layout]") {
  CHECK(sizeof(SignalLayout) == 40);
  CHECK(offsetof(SignalLayout, factor) == 0);
  CHECK(offsetof(SignalLayout, offset) == 8);
  CHECK(offsetof(SignalLayout, minimum) == 16);
  CHECK(offsetof(SignalLayout, maximum) == 24);
  CHECK(offsetof(SignalLayout, start_bit) == 32);
  CHECK(offsetof(SignalLayout, length) == 34);
  CHECK(offsetof(SignalLayout, byte_order) == 35);
  CHECK(offsetof(SignalLayout, is_signed) == 36);
  CHECK(offsetof(SignalLayout, value_type) == 37);
  CHECK(offsetof(SignalLayout, reserved) == 38);
}

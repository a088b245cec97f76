// The float32 rule of validate_signal_layout (docs/can-codec.md): the loader (prepare_io_binding
// checks every bound signal with it) refuses a signal whose raw values decode beyond float32, the
// type of the policy's inputs and outputs, and a range float32 cannot hold.
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>

#include "runtime/can/signal_codec.h"
#include "runtime/can/signal_layout.h"
#include "tests/can/make_signal.h"

using namespace flipnet::can;
using flipnet::ErrorCode;
using flipnet::testing::kIntel;
using flipnet::testing::make_signal;

namespace {
ErrorCode code_of(const SignalLayout& s) {
  return validate_signal_layout(s, 8).code;
}
}  // namespace

TEST_CASE("an integer signal whose raw values decode beyond float32 is refused",
          "[signal_layout]") {
  // Factor 1e308: raw 0 decodes to 0 and every other raw value to infinity in float32.
  const SignalLayout huge = make_signal(0, 8, kIntel, false, 1e308, 0);
  CHECK(code_of(huge) == ErrorCode::kBadSignalScaling);
  CHECK(decoded_span(huge).low == 0.0);
  CHECK(decoded_span(huge).high > FLT_MAX);
  // The decoder refuses it too, rather than hand the model an infinity.
  uint8_t bytes[8] = {1};
  double physical = 0.0;
  CHECK(decode_signal(huge, {bytes, sizeof bytes}, &physical).code == ErrorCode::kBadSignalScaling);

  // Exactly at the edge: raw 255 decodes to FLT_MAX.
  CHECK(code_of(make_signal(0, 8, kIntel, false, FLT_MAX / 255, 0)) == ErrorCode::kOk);
  CHECK(code_of(make_signal(0, 8, kIntel, false, FLT_MAX / 254, 0)) ==
        ErrorCode::kBadSignalScaling);
  // A negative factor and a signed signal swap and widen the ends; the offset shifts them.
  CHECK(code_of(make_signal(0, 8, kIntel, true, -FLT_MAX / 128, 0)) == ErrorCode::kOk);
  CHECK(code_of(make_signal(0, 8, kIntel, true, -FLT_MAX / 127, 0)) ==
        ErrorCode::kBadSignalScaling);
  CHECK(code_of(make_signal(0, 8, kIntel, false, 1, FLT_MAX)) == ErrorCode::kOk);
  CHECK(code_of(make_signal(0, 8, kIntel, false, 1e36, FLT_MAX)) == ErrorCode::kBadSignalScaling);
  CHECK(code_of(make_signal(0, 8, kIntel, false, 1, -1e39)) == ErrorCode::kBadSignalScaling);
  // 64 bits: 2^64 * 1e19 = 1.8e38 fits, 2^64 * 1e20 does not.
  CHECK(code_of(make_signal(0, 64, kIntel, false, 1e19, 0)) == ErrorCode::kOk);
  CHECK(code_of(make_signal(0, 64, kIntel, false, 1e20, 0)) == ErrorCode::kBadSignalScaling);
  CHECK(code_of(make_signal(0, 64, kIntel, true, -1e20, 0)) == ErrorCode::kBadSignalScaling);
}

TEST_CASE("a range float32 cannot hold is refused, for every value type", "[signal_layout]") {
  CHECK(code_of(make_signal(0, 8, kIntel, false, 1, 0, 0, 1e39)) == ErrorCode::kBadSignalRange);
  CHECK(code_of(make_signal(0, 8, kIntel, false, 1, 0, -1e39, 10)) == ErrorCode::kBadSignalRange);
  CHECK(code_of(make_signal(0, 8, kIntel, false, 1, 0, 0, FLT_MAX)) == ErrorCode::kOk);
  CHECK(code_of(make_signal(0, 32, kIntel, true, 1, 0, -1e39, 0, ValueType::kFloat32)) ==
        ErrorCode::kBadSignalRange);
  CHECK(code_of(make_signal(0, 64, kIntel, true, 1, 0, 0, 1e300, ValueType::kFloat64)) ==
        ErrorCode::kBadSignalRange);
  CHECK(code_of(make_signal(0, 64, kIntel, true, 1, 0, -FLT_MAX, FLT_MAX, ValueType::kFloat64)) ==
        ErrorCode::kOk);
}

TEST_CASE("a float signal's scaling must keep raw values -1 to 1 inside float32",
          "[signal_layout]") {
  // A float raw value may itself be infinite or NaN, so only the scaling is checked: 1e308 would
  // make every non-zero float32 raw value infinite.
  CHECK(code_of(make_signal(0, 32, kIntel, true, 1e308, 0, 0, 0, ValueType::kFloat32)) ==
        ErrorCode::kBadSignalScaling);
  CHECK(code_of(make_signal(0, 64, kIntel, true, 1e308, 0, 0, 0, ValueType::kFloat64)) ==
        ErrorCode::kBadSignalScaling);
  CHECK(code_of(make_signal(0, 32, kIntel, true, 1, 1e39, 0, 0, ValueType::kFloat32)) ==
        ErrorCode::kBadSignalScaling);
  // Ordinary float signals, and factors above 1, still pass.
  CHECK(code_of(make_signal(0, 32, kIntel, true, 1, 0, 0, 0, ValueType::kFloat32)) ==
        ErrorCode::kOk);
  CHECK(code_of(make_signal(0, 32, kIntel, true, 2, 10, 0, 0, ValueType::kFloat32)) ==
        ErrorCode::kOk);
  CHECK(code_of(make_signal(0, 64, kIntel, true, 1, 0, 0, 0, ValueType::kFloat64)) ==
        ErrorCode::kOk);
}

TEST_CASE("a decoded value beyond float32 reaches the policy as an infinity of its sign",
          "[signal_layout]") {
  // A float64 raw value of 1e300 passes the scaling rule (raw values -1 to 1) but not float32.
  CHECK(physical_to_float32(1e300) == HUGE_VALF);
  CHECK(physical_to_float32(-1e300) == -HUGE_VALF);
  CHECK(physical_to_float32(kFloat32Max) == FLT_MAX);
  CHECK(physical_to_float32(-kFloat32Max) == -FLT_MAX);
  CHECK(physical_to_float32(1.5) == 1.5f);
  CHECK(std::isnan(physical_to_float32(std::nan(""))));
}

// Between a signal's raw bits and its physical value: physical = raw * factor + offset, in double.
// Encoding rounds half away from zero and never wraps: a value beyond the signal's [minimum,
// maximum] or beyond what its bits can hold is clamped to the nearest end and reported, so an
// actuator command of 300 in an 8-bit signal goes out as 255, never as 44.
#pragma once

#include <cstdint>

#include "runtime/can/signal_layout.h"
#include "runtime/status.h"

namespace flipnet::can {

// Integer raw bits (sign-extended when signed) or the IEEE float they hold, scaled. A float signal
// may carry NaN or infinity; it is passed on as it is (Policy::step refuses such observations).
// Integers beyond 2^53 lose precision in the double. `signal` must be valid (decode_signal checks
// it); a length outside 1-64 gives NaN.
double raw_to_physical(const SignalLayout& signal, uint64_t bits);

// raw = (physical - offset) / factor in double, then:
// - integer signals: rounded half away from zero (2.5 -> 3, -2.5 -> -3), then clamped to the raw
//   values inside [minimum, maximum] (when the signal has a range) and to the bit width's range;
// - float signals: physical clamped to [minimum, maximum] when there is a range, raw rounded to
//   nearest by the float conversion and clamped to the finite float range.
// *clamped says whether the value was outside either range (for integer signals by more than
// 1e-6 of a raw step, cantools' tolerance); ±infinity clamps. NaN is refused with kValueIsNaN and
// *bits is left as it was. On success *bits holds the low `length` bits to write. Validates
// `signal` first (against a 64-byte payload; placement is the writer's concern).
Status physical_to_raw(const SignalLayout& signal, double physical, uint64_t* bits, bool* clamped);

}  // namespace flipnet::can

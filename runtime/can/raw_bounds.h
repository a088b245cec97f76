// Which raw values an integer signal may carry: those of its bit width, and within them those its
// physical [minimum, maximum] allows. In raw steps as doubles, so validation and encode share one
// definition of "in range"; the integer limits are powers of two and therefore exact.
#pragma once

#include <cmath>
#include <limits>

#include "runtime/can/signal_layout.h"

namespace flipnet::can {

// Slack, in raw steps, before a value counts as outside the range: cantools' |factor| * 1e-6
// tolerance in physical units, so that 0.1 * 3 against a maximum of 0.3 is not "clamped".
constexpr double kRangeTolerance = 1e-6;

struct RawBounds {
  double range_low;   // the physical range in raw steps, -inf when the signal has none
  double range_high;  // +inf when the signal has none
  double int_low;     // lowest raw integer: -2^(length-1) signed, 0 unsigned
  double int_end;     // one past the highest: 2^(length-1) signed, 2^length unsigned
};

// For a signal whose length, factor and offset are valid (a negative factor swaps the ends).
inline RawBounds raw_bounds(const SignalLayout& signal) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  RawBounds b{-kInf, kInf, 0.0, std::ldexp(1.0, signal.length)};
  if (signal.is_signed) {
    b.int_end = std::ldexp(1.0, signal.length - 1);
    b.int_low = -b.int_end;
  }
  if (has_range(signal)) {
    const double a = (signal.minimum - signal.offset) / signal.factor;
    const double z = (signal.maximum - signal.offset) / signal.factor;
    b.range_low = a < z ? a : z;
    b.range_high = a < z ? z : a;
  }
  return b;
}

// The lowest and highest integer raw value inside the range (tolerance included); may lie outside
// the integer range, which clamping handles after.
inline double lowest_raw_in_range(const RawBounds& b) {
  return std::ceil(b.range_low - kRangeTolerance);
}
inline double highest_raw_in_range(const RawBounds& b) {
  return std::floor(b.range_high + kRangeTolerance);
}

}  // namespace flipnet::can

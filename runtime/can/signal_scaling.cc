#include "runtime/can/signal_scaling.h"

#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>

#include "runtime/can/can_frame.h"
#include "runtime/can/raw_bounds.h"
#include "runtime/can/signal_bits.h"

namespace flipnet::can {
namespace {

// Floats are reinterpreted through memcpy of a fixed-width integer: the bits, not host memory
// order, define the value, and memcpy is the one defined way to do it in C++17.
float float_from_bits(uint32_t bits) {
  float value = 0.0f;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}
double double_from_bits(uint64_t bits) {
  double value = 0.0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}
uint32_t bits_from_float(float value) {
  uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}
uint64_t bits_from_double(double value) {
  uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

double clamp_to(double value, double low, double high, bool* clamped) {
  if (value < low) {
    *clamped = true;
    return low;
  }
  if (value > high) {
    *clamped = true;
    return high;
  }
  return value;
}

uint64_t integer_raw(const SignalLayout& signal, double raw, bool* clamped) {
  const RawBounds b = raw_bounds(signal);
  // Outside the range, or beyond the bit width by more than the tolerance (int_end - 1 is inexact
  // past 2^53, so the width is checked again on the rounded value below).
  *clamped = raw < b.range_low - kRangeTolerance || raw > b.range_high + kRangeTolerance ||
             raw < b.int_low - kRangeTolerance || raw > (b.int_end - 1) + kRangeTolerance;
  // std::round is half away from zero whatever the FPU rounding mode.
  double q = std::round(raw);
  if (has_range(signal)) {
    // The raw values that decode inside [minimum, maximum]: rounding alone could step outside
    // a range whose ends are not multiples of the factor.
    const double low = lowest_raw_in_range(b), high = highest_raw_in_range(b);
    if (q < low) q = low;
    if (q > high) q = high;
  }
  // The bit width last, against exact powers of two, so the conversions only ever see an
  // integer the target type holds.
  if (q < b.int_low || q >= b.int_end) *clamped = true;
  if (signal.is_signed) {
    if (q < b.int_low) return uint64_t{1} << (signal.length - 1);  // -2^(length-1)
    if (q >= b.int_end) return low_bits_mask(signal.length - 1);   // 2^(length-1) - 1
    return static_cast<uint64_t>(static_cast<int64_t>(q)) & low_bits_mask(signal.length);
  }
  if (q < 0.0) return 0;
  if (q >= b.int_end) return low_bits_mask(signal.length);
  return static_cast<uint64_t>(q);
}

}  // namespace

double raw_to_physical(const SignalLayout& signal, uint64_t bits) {
  // Unchecked by contract, but a length that would make a shift undefined gives NaN instead.
  if (signal.length < 1 || signal.length > 64) return std::numeric_limits<double>::quiet_NaN();
  double raw = 0.0;
  switch (static_cast<ValueType>(signal.value_type)) {
    case ValueType::kFloat32:
      raw = float_from_bits(static_cast<uint32_t>(bits));
      break;
    case ValueType::kFloat64:
      raw = double_from_bits(bits);
      break;
    default:
      raw = signal.is_signed ? static_cast<double>(sign_extend(bits, signal.length))
                             : static_cast<double>(bits & low_bits_mask(signal.length));
      break;
  }
  return raw * signal.factor + signal.offset;
}

Status physical_to_raw(const SignalLayout& signal, double physical, uint64_t* bits, bool* clamped) {
  FLIPNET_RETURN_IF_ERROR(validate_signal_layout(signal, kMaxFdPayload));
  if (std::isnan(physical)) return Status::Error(ErrorCode::kValueIsNaN, "signal value");
  bool out_of_range = false;
  const auto type = static_cast<ValueType>(signal.value_type);
  if (type == ValueType::kInteger) {
    *bits = integer_raw(signal, (physical - signal.offset) / signal.factor, &out_of_range);
  } else {
    if (has_range(signal)) {
      physical = clamp_to(physical, signal.minimum, signal.maximum, &out_of_range);
    }
    const double raw = (physical - signal.offset) / signal.factor;
    if (type == ValueType::kFloat32) {
      *bits = bits_from_float(static_cast<float>(clamp_to(raw, -FLT_MAX, FLT_MAX, &out_of_range)));
    } else {
      *bits = bits_from_double(clamp_to(raw, -DBL_MAX, DBL_MAX, &out_of_range));
    }
  }
  *clamped = out_of_range;
  return Status::Ok();
}

}  // namespace flipnet::can

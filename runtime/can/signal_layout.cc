#include "runtime/can/signal_layout.h"

#include <cfloat>
#include <cmath>

#include "runtime/can/can_frame.h"
#include "runtime/can/raw_bounds.h"

namespace flipnet::can {
namespace {

static_assert(kFloat32Max == static_cast<double>(FLT_MAX), "kFloat32Max is FLT_MAX");

bool within_float32(double value) {
  return value >= -kFloat32Max && value <= kFloat32Max;
}

Status validate_scaling(const SignalLayout& signal) {
  if (!std::isfinite(signal.factor) || signal.factor == 0.0 || !std::isfinite(signal.offset)) {
    return Status::Error(ErrorCode::kBadSignalScaling, "signal factor/offset");
  }
  if (!std::isfinite(signal.minimum) || !std::isfinite(signal.maximum) ||
      signal.minimum > signal.maximum) {
    return Status::Error(ErrorCode::kBadSignalRange, "signal minimum/maximum");
  }
  // The control loop compares float32 values with float(minimum) and float(maximum).
  if (has_range(signal) && !(within_float32(signal.minimum) && within_float32(signal.maximum))) {
    return Status::Error(ErrorCode::kBadSignalRange, "signal minimum/maximum beyond float32");
  }
  const PhysicalSpan span = decoded_span(signal);
  if (!(within_float32(span.low) && within_float32(span.high))) {
    return Status::Error(ErrorCode::kBadSignalScaling, "signal scaling beyond float32");
  }
  if (signal.value_type != static_cast<uint8_t>(ValueType::kInteger)) return Status::Ok();
  // An integer signal whose range holds no raw value (narrower than a step between two of them,
  // or beside the bit width's range) could encode nothing inside it: refuse it up front.
  const RawBounds b = raw_bounds(signal);
  const double low = lowest_raw_in_range(b), high = highest_raw_in_range(b);
  if (low > high || low >= b.int_end || high < b.int_low) {
    return Status::Error(ErrorCode::kBadSignalRange, "signal range holds no raw value");
  }
  return Status::Ok();
}

}  // namespace

float physical_to_float32(double physical) {
  if (physical > kFloat32Max) return HUGE_VALF;
  if (physical < -kFloat32Max) return -HUGE_VALF;
  return static_cast<float>(physical);
}

PhysicalSpan decoded_span(const SignalLayout& signal) {
  double raw_low = -1.0, raw_high = 1.0;  // float signals
  if (signal.value_type == static_cast<uint8_t>(ValueType::kInteger)) {
    const RawBounds b = raw_bounds(signal);
    raw_low = b.int_low;
    raw_high = b.int_end - 1.0;  // 2^64 - 1 rounds to 2^64, as the decoded double does
  }
  const double a = raw_low * signal.factor + signal.offset;
  const double z = raw_high * signal.factor + signal.offset;
  return a < z ? PhysicalSpan{a, z} : PhysicalSpan{z, a};
}

Status validate_signal_placement(const SignalLayout& signal, size_t payload_length) {
  if (payload_length > kMaxFdPayload ||
      !is_valid_fd_length(static_cast<uint32_t>(payload_length))) {
    return Status::Error(ErrorCode::kBadPayloadLength, "signal payload");
  }
  if (signal.byte_order > static_cast<uint8_t>(ByteOrder::kIntel)) {
    return Status::Error(ErrorCode::kUnknownEnumValue, "signal byte order", signal.byte_order);
  }
  if (signal.value_type > static_cast<uint8_t>(ValueType::kFloat64)) {
    return Status::Error(ErrorCode::kUnknownEnumValue, "signal value type", signal.value_type);
  }
  if (signal.is_signed > 1 || signal.reserved[0] != 0 || signal.reserved[1] != 0) {
    return Status::Error(ErrorCode::kUnknownEnumValue, "signal flags");
  }
  const uint32_t length = signal.length;
  const auto type = static_cast<ValueType>(signal.value_type);
  if (length < 1 || length > 64 || (type == ValueType::kFloat32 && length != 32) ||
      (type == ValueType::kFloat64 && length != 64)) {
    return Status::Error(ErrorCode::kBadSignalLength, "signal length", length);
  }
  // Intel counts up from the LSB; Motorola is contiguous in the big-endian bit stream from its MSB.
  const uint32_t first = signal.byte_order == static_cast<uint8_t>(ByteOrder::kIntel)
                             ? signal.start_bit
                             : motorola_msb_position(signal.start_bit);
  if (first + length > 8 * payload_length) {
    return Status::Error(ErrorCode::kSignalOutsidePayload, "signal start bit", signal.start_bit);
  }
  return Status::Ok();
}

Status validate_signal_layout(const SignalLayout& signal, size_t payload_length) {
  FLIPNET_RETURN_IF_ERROR(validate_signal_placement(signal, payload_length));
  return validate_scaling(signal);
}

}  // namespace flipnet::can

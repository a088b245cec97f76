// Where a signal sits in a CAN payload and how its raw bits map to a physical value: the DBC
// `SG_` line (start|length@order sign (factor,offset) [min|max]) plus `SIG_VALTYPE_`. Plain data
// of a fixed 40-byte layout, so a later exporter step can store arrays of it in a blob section;
// the enums are kept as u8 fields so a stored unknown value is refused by validation, not UB.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "runtime/status.h"

namespace flipnet::can {

// The DBC `@` flag: 1 = Intel (little-endian), 0 = Motorola (big-endian). The often copied
// "DBC File Format Documentation" states it backwards; CANdb++ and cantools use these values.
enum class ByteOrder : uint8_t { kMotorola = 0, kIntel = 1 };

// The DBC SIG_VALTYPE_ value: 0 integer (no SIG_VALTYPE_ line), 1 IEEE float32, 2 IEEE float64.
enum class ValueType : uint8_t { kInteger = 0, kFloat32 = 1, kFloat64 = 2 };

struct SignalLayout {
  double factor;        // offset 0: physical = raw * factor + offset; finite, non-zero
  double offset;        // offset 8: finite
  double minimum;       // offset 16: physical range; minimum == maximum == 0 means no range
  double maximum;       // offset 24
  uint16_t start_bit;   // offset 32: DBC start bit: the LSB for Intel, the MSB for Motorola,
                        //   numbered 8 * byte + bit with bit 0 the LSB of a byte
  uint8_t length;       // offset 34: bits, 1-64 (32 for float32, 64 for float64)
  uint8_t byte_order;   // offset 35: ByteOrder
  uint8_t is_signed;    // offset 36: 1 = two's complement (DBC `-`); ignored for floats
  uint8_t value_type;   // offset 37: ValueType
  uint8_t reserved[2];  // offset 38: 0, so a later version can give them meaning
};
static_assert(sizeof(SignalLayout) == 40, "SignalLayout layout");
static_assert(offsetof(SignalLayout, start_bit) == 32, "SignalLayout layout");
static_assert(std::is_trivial<SignalLayout>::value, "SignalLayout must stay plain data");
static_assert(std::is_standard_layout<SignalLayout>::value, "SignalLayout must stay plain data");

// DBC writes "no range" as [0|0].
constexpr bool has_range(const SignalLayout& signal) {
  return !(signal.minimum == 0.0 && signal.maximum == 0.0);
}

// The signal's MSB as a position in the payload read as one big-endian bit stream (position 0 =
// bit 7 of byte 0, 8 = bit 7 of byte 1): for Motorola signals, which occupy positions
// msb_position .. msb_position + length - 1 of that stream (cantools' `start_bit()`).
constexpr uint32_t motorola_msb_position(uint32_t start_bit) {
  return 8 * (start_bit / 8) + (7 - start_bit % 8);
}

// The largest finite float32, as a double: the policy's inputs and outputs are float32, so the
// physical values a bound signal carries must lie within +-kFloat32Max (docs/can-codec.md).
constexpr double kFloat32Max = 3.4028234663852886e38;  // FLT_MAX

// A decoded physical value as the policy's float32 input: beyond +-kFloat32Max an infinity of its
// sign, where a plain cast would be undefined; the loop's input check refuses it like a NaN.
float physical_to_float32(double physical);

// The lowest and highest raw * factor + offset, computed in double as decoding computes it, over
// the raw values the float32 rule covers: for integer signals every integer of the bit width; for
// float signals the raw values -1 to 1 only, since a float raw value may itself be infinite, NaN
// or (float64) beyond float32, so no scaling makes every frame finite, but a factor such as 1e308
// would turn every non-zero float32 into infinity. For a signal whose length and type are valid.
struct PhysicalSpan {
  double low;
  double high;
};
PhysicalSpan decoded_span(const SignalLayout& signal);

// The checks that make encode and decode total over `payload_length` bytes: known enums and flags,
// reserved zero, length 1-64 (32/64 for floats), every bit inside the payload, a valid CAN/CAN FD
// payload length, finite non-zero factor, finite offset, and a finite ordered range that holds at
// least one raw value of the signal's integer range. Then what float32 needs: a range within
// +-kFloat32Max (kBadSignalRange) and a decoded_span within it (kBadSignalScaling), so every raw
// value of an integer signal decodes to a finite float32. The codec runs it on every call.
Status validate_signal_layout(const SignalLayout& signal, size_t payload_length);

// Only the placement part of the above (enums, length, bits inside the payload), for code that
// moves raw bits without scaling them.
Status validate_signal_placement(const SignalLayout& signal, size_t payload_length);

}  // namespace flipnet::can

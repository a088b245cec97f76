// Moving a signal's raw bits in and out of a payload, for both DBC byte orders. Positions are
// computed arithmetically from byte index and bit-in-byte, so the result is the same on a
// little- or big-endian ECU; no host memory is reinterpreted.
#pragma once

#include <cstdint>

#include "runtime/can/signal_layout.h"
#include "runtime/span.h"
#include "runtime/status.h"

namespace flipnet::can {

// The signal's `length` bits as an unsigned number (its LSB at bit 0, zero above `length`).
// Checks placement (validate_signal_placement) against payload.size first.
Status read_signal_bits(const SignalLayout& signal, ByteSpan payload, uint64_t* bits);

// Writes the low `length` bits of `bits` into the signal's place; every other payload bit keeps its
// value, so several signals can be encoded into one shared payload. Higher bits of `bits` are
// ignored. Nothing is written when placement is invalid.
Status write_signal_bits(const SignalLayout& signal, uint64_t bits, MutableByteSpan payload);

// Two's complement sign extension of the low `length` (1-64) bits.
constexpr int64_t sign_extend(uint64_t bits, uint32_t length) {
  const uint64_t sign = uint64_t{1} << (length - 1);
  const uint64_t value = length == 64 ? bits : bits & ((sign << 1) - 1);
  // (value ^ sign) - sign, done in unsigned arithmetic and converted once: no signed overflow.
  return static_cast<int64_t>((value ^ sign) - sign);
}

// The mask of the low `length` (1-64) bits.
constexpr uint64_t low_bits_mask(uint32_t length) {
  return length >= 64 ? ~uint64_t{0} : (uint64_t{1} << length) - 1;
}

}  // namespace flipnet::can

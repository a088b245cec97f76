#include "runtime/can/signal_bits.h"

namespace flipnet::can {
namespace {

constexpr uint32_t min_u32(uint32_t a, uint32_t b) {
  return a < b ? a : b;
}

constexpr uint8_t byte_mask(uint32_t bits) {
  return static_cast<uint8_t>((1u << bits) - 1u);  // bits 1-8
}

// Intel: signal bit i is payload bit start + i (bit 0 = LSB of byte 0). Whole runs of a byte at
// a time, LSB first.
uint64_t read_intel(const uint8_t* payload, uint32_t start, uint32_t length) {
  uint64_t bits = 0;
  for (uint32_t done = 0, at = start; done < length;) {
    const uint32_t shift = at % 8, take = min_u32(8 - shift, length - done);
    const uint32_t chunk = (payload[at / 8] >> shift) & byte_mask(take);
    bits |= uint64_t{chunk} << done;
    done += take;
    at += take;
  }
  return bits;
}

void write_intel(uint8_t* payload, uint32_t start, uint32_t length, uint64_t bits) {
  for (uint32_t done = 0, at = start; done < length;) {
    const uint32_t shift = at % 8, take = min_u32(8 - shift, length - done);
    const uint32_t mask = uint32_t{byte_mask(take)} << shift;
    const uint32_t chunk = (static_cast<uint32_t>(bits >> done) << shift) & mask;
    payload[at / 8] = static_cast<uint8_t>((payload[at / 8] & ~mask) | chunk);
    done += take;
    at += take;
  }
}

// Motorola: the signal is contiguous in the payload read as one big-endian bit stream (stream
// position p is bit 7 - p % 8 of byte p / 8), MSB first from motorola_msb_position(start).
uint64_t read_motorola(const uint8_t* payload, uint32_t msb, uint32_t length) {
  uint64_t bits = 0;
  for (uint32_t done = 0, at = msb; done < length;) {
    const uint32_t room = 8 - at % 8, take = min_u32(room, length - done);
    const uint32_t chunk = (payload[at / 8] >> (room - take)) & byte_mask(take);
    bits = (bits << take) | chunk;  // done + take <= 64, so no bit of the signal is shifted out
    done += take;
    at += take;
  }
  return bits;
}

void write_motorola(uint8_t* payload, uint32_t msb, uint32_t length, uint64_t bits) {
  for (uint32_t done = 0, at = msb; done < length;) {
    const uint32_t room = 8 - at % 8, take = min_u32(room, length - done);
    const uint32_t shift = room - take;
    const uint32_t mask = uint32_t{byte_mask(take)} << shift;
    // The `take` bits below the ones already written, counted from the signal's MSB.
    const uint32_t chunk = (static_cast<uint32_t>(bits >> (length - done - take)) << shift) & mask;
    payload[at / 8] = static_cast<uint8_t>((payload[at / 8] & ~mask) | chunk);
    done += take;
    at += take;
  }
}

bool is_intel(const SignalLayout& signal) {
  return signal.byte_order == static_cast<uint8_t>(ByteOrder::kIntel);
}

}  // namespace

Status read_signal_bits(const SignalLayout& signal, ByteSpan payload, uint64_t* bits) {
  FLIPNET_RETURN_IF_ERROR(validate_signal_placement(signal, payload.size));
  *bits = is_intel(signal)
              ? read_intel(payload.data, signal.start_bit, signal.length)
              : read_motorola(payload.data, motorola_msb_position(signal.start_bit), signal.length);
  return Status::Ok();
}

Status write_signal_bits(const SignalLayout& signal, uint64_t bits, MutableByteSpan payload) {
  FLIPNET_RETURN_IF_ERROR(validate_signal_placement(signal, payload.size));
  if (is_intel(signal)) {
    write_intel(payload.data, signal.start_bit, signal.length, bits);
  } else {
    write_motorola(payload.data, motorola_msb_position(signal.start_bit), signal.length, bits);
  }
  return Status::Ok();
}

}  // namespace flipnet::can

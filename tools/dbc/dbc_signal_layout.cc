#include "tools/dbc/dbc_signal_layout.h"

namespace flipnet::tools {
namespace {

// Big-endian bit number <-> DBC bit number: the same byte, the bit mirrored within it.
uint64_t mirror_in_byte(uint64_t bit) {
  return 8 * (bit / 8) + 7 - bit % 8;
}

}  // namespace

uint64_t dbc_signal_bits_needed(const DbcSignal& signal) {
  const uint64_t start = signal.byte_order == DbcByteOrder::kIntel
                             ? signal.start_bit
                             : mirror_in_byte(signal.start_bit);
  return start + signal.length;
}

bool dbc_signal_fits(const DbcSignal& signal, uint32_t message_length) {
  return signal.length > 0 && dbc_signal_bits_needed(signal) <= 8 * uint64_t{message_length};
}

uint64_t dbc_signal_lsb_bit(const DbcSignal& signal) {
  if (signal.byte_order == DbcByteOrder::kIntel) return signal.start_bit;
  return mirror_in_byte(dbc_signal_bits_needed(signal) - 1);
}

uint64_t dbc_signal_msb_bit(const DbcSignal& signal) {
  if (signal.byte_order == DbcByteOrder::kIntel)
    return uint64_t{signal.start_bit} + signal.length - 1;
  return signal.start_bit;
}

}  // namespace flipnet::tools

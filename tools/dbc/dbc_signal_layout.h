// Where a signal's bits are in the payload, by the rules of docs/can-codec.md
// section 2. Bit b = 8 * byte + bit_in_byte, bit 0 the LSB of byte 0.
//   Intel (@1):    start is the LSB; bits start .. start + length - 1.
//   Motorola (@0): start is the MSB; towards the LSB the bit number falls within a byte and
//                  continues at bit 7 of the next byte. In big-endian numbering (n = 0 the MSB
//                  of byte 0) the MSB is n = 8 * (start / 8) + 7 - start % 8 and the signal
//                  takes n .. n + length - 1.
#pragma once

#include <cstdint>

#include "tools/dbc/dbc_model.h"

namespace flipnet::tools {

// The payload length in bits the signal needs: start + length (Intel) or n + length
// (Motorola). The signal fits a message of L bytes if this is at most 8 * L.
uint64_t dbc_signal_bits_needed(const DbcSignal& signal);
bool dbc_signal_fits(const DbcSignal& signal, uint32_t message_length);

// Bit numbers (as above) of the signal's least and most significant bits.
uint64_t dbc_signal_lsb_bit(const DbcSignal& signal);
uint64_t dbc_signal_msb_bit(const DbcSignal& signal);

}  // namespace flipnet::tools

// Builds a SignalLayout the way a DBC `SG_` line reads, so tests state signals as
// `start|length@order sign (factor,offset) [min|max]`.
#pragma once

#include "runtime/can/signal_layout.h"

namespace flipnet::testing {

inline can::SignalLayout make_signal(uint32_t start_bit, uint32_t length, can::ByteOrder order,
                                     bool is_signed, double factor = 1.0, double offset = 0.0,
                                     double minimum = 0.0, double maximum = 0.0,
                                     can::ValueType type = can::ValueType::kInteger) {
  can::SignalLayout s{};
  s.start_bit = static_cast<uint16_t>(start_bit);
  s.length = static_cast<uint8_t>(length);
  s.byte_order = static_cast<uint8_t>(order);
  s.is_signed = is_signed ? 1 : 0;
  s.value_type = static_cast<uint8_t>(type);
  s.factor = factor;
  s.offset = offset;
  s.minimum = minimum;
  s.maximum = maximum;
  return s;
}

constexpr can::ByteOrder kIntel = can::ByteOrder::kIntel;
constexpr can::ByteOrder kMotorola = can::ByteOrder::kMotorola;

}  // namespace flipnet::testing

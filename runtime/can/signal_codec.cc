#include "runtime/can/signal_codec.h"

#include "runtime/can/signal_bits.h"
#include "runtime/can/signal_scaling.h"

namespace flipnet::can {

Status decode_signal(const SignalLayout& signal, ByteSpan payload, double* physical) {
  FLIPNET_RETURN_IF_ERROR(validate_signal_layout(signal, payload.size));
  uint64_t bits = 0;
  FLIPNET_RETURN_IF_ERROR(read_signal_bits(signal, payload, &bits));
  *physical = raw_to_physical(signal, bits);
  return Status::Ok();
}

Status encode_signal(const SignalLayout& signal, double physical, MutableByteSpan payload,
                     bool* clamped) {
  FLIPNET_RETURN_IF_ERROR(validate_signal_layout(signal, payload.size));
  uint64_t bits = 0;
  bool out_of_range = false;
  FLIPNET_RETURN_IF_ERROR(physical_to_raw(signal, physical, &bits, &out_of_range));
  FLIPNET_RETURN_IF_ERROR(write_signal_bits(signal, bits, payload));
  *clamped = out_of_range;
  return Status::Ok();
}

}  // namespace flipnet::can

// Decoding and encoding one signal of a CAN payload: placement (signal_bits.h) and scaling
// (signal_scaling.h) together, with the layout validated against the payload on every call, so a
// bad layout or a short payload is an error and never an out-of-bounds access. No heap, no state.
#pragma once

#include "runtime/can/can_frame.h"
#include "runtime/can/signal_layout.h"
#include "runtime/span.h"
#include "runtime/status.h"

namespace flipnet::can {

// *physical = raw * factor + offset (see raw_to_physical). Leaves *physical alone on error.
Status decode_signal(const SignalLayout& signal, ByteSpan payload, double* physical);

// Encodes `physical` into the signal's bits of `payload`, leaving every other bit as it was (see
// physical_to_raw for rounding and clamping). *clamped reports a value that did not fit. On error
// (NaN, invalid layout, signal outside the payload) the payload is not touched.
Status encode_signal(const SignalLayout& signal, double physical, MutableByteSpan payload,
                     bool* clamped);

// The same over a frame's payload (frame.length bytes).
inline Status decode_signal(const SignalLayout& signal, const CanFrame& frame, double* physical) {
  return decode_signal(signal, payload_of(frame), physical);
}
inline Status encode_signal(const SignalLayout& signal, double physical, CanFrame& frame,
                            bool* clamped) {
  return encode_signal(signal, physical, payload_of(frame), clamped);
}

}  // namespace flipnet::can

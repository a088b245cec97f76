#include "tests/realtime/sensor_feed.h"

#include "ports/linux/monotonic_clock.h"
#include "runtime/can/e2e_profile05.h"
#include "runtime/can/signal_codec.h"

namespace flipnet::tools::ecu::testing {

size_t SensorFeed::receive(Span<control::ReceivedFrame> out, bool* more) {
  ++receive_calls_;
  if (hook != nullptr) hook(receive_calls_, hook_context);
  size_t n = 0;
  for (uint32_t m = 0; m < binding_.message_count && n < out.size; ++m) {
    if (binding_.is_receive(m)) fill(m, &out[n++]);
  }
  *more = false;
  health_.rx_frames += n;
  return n;
}

bool SensorFeed::send(const can::CanFrame&) {
  ++health_.tx_frames;
  return true;
}

void SensorFeed::fill(uint32_t message, control::ReceivedFrame* out) {
  const blob::MessageRecord& m = binding_.messages[message];
  *out = control::ReceivedFrame{};
  out->frame.id = m.id;
  out->frame.extended = m.extended;
  out->frame.fd = m.fd;
  out->frame.length = m.length;
  // A slow triangle wave through the middle tenth of each signal's range (or around 0).
  const double wave = static_cast<double>(receive_calls_ % 200) / 100.0 - 1.0;
  for (uint32_t s = m.first_signal; s < m.first_signal + m.signal_count; ++s) {
    const can::SignalLayout& layout = binding_.signals[s].layout;
    const double middle = 0.5 * (layout.minimum + layout.maximum);
    const double half =
        layout.maximum > layout.minimum ? 0.5 * (layout.maximum - layout.minimum) : 1.0;
    bool clamped = false;
    (void)can::encode_signal(layout, middle + 0.1 * half * wave, out->frame, &clamped);
  }
  if (binding_.has_e2e(message)) {
    can::E2eP05ProtectState state{counters_[message]++};
    (void)can::e2e_p05_protect(m.e2e, &state, can::payload_of(out->frame));
  }
  out->received_ns = linux_port::monotonic_ns();
}

}  // namespace flipnet::tools::ecu::testing

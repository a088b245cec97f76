#include "tools/latency/sensor_frames.h"

#include <algorithm>
#include <string>

#include "runtime/can/signal_codec.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools::latency {
namespace {

std::string reason(const Status& status) {
  char text[160];
  return format_status(status, text, sizeof text);
}

can::CanFrame empty_frame(const blob::MessageRecord& record) {
  can::CanFrame frame{};
  frame.id = record.id;
  frame.extended = record.extended;
  frame.fd = record.fd;
  frame.length = record.length;
  return frame;
}

}  // namespace

SensorFrames::SensorFrames(const can::IoBinding& binding, uint32_t trigger) : binding_(binding) {
  for (uint32_t m = 0; m < binding.message_count; ++m) {
    if (binding.is_receive(m) && m != trigger) messages_.push_back(m);
  }
  messages_.push_back(trigger);
  for (uint32_t i = 0; i < count(); ++i) {
    const uint32_t m = messages_[i];
    if (!binding.has_e2e(m)) continue;
    can::CanFrame frame = empty_frame(binding.messages[m]);
    can::E2eP05ProtectState scratch;
    const Status status =
        can::e2e_p05_protect(binding.messages[m].e2e, &scratch, can::payload_of(frame));
    if (!status.ok())
      throw ToolError(std::string(binding.message_name(m)) + ": E2E protect: " + reason(status));
  }
}

uint32_t SensorFrames::encode(const float* row, can::CanFrame* frames) const {
  uint32_t moved = 0;
  for (uint32_t i = 0; i < count(); ++i) {
    const uint32_t m = messages_[i];
    const blob::MessageRecord& record = binding_.messages[m];
    can::CanFrame& frame = frames[i];
    frame = empty_frame(record);
    for (uint32_t s = record.first_signal; s < record.first_signal + record.signal_count; ++s) {
      const blob::SignalRecord& signal = binding_.signals[s];
      double value = row[signal.model_index];
      if (can::has_range(signal.layout)) {
        const double inside =
            std::min(std::max(value, signal.layout.minimum), signal.layout.maximum);
        moved += inside != value ? 1 : 0;
        value = inside;
      }
      bool clamped = false;  // the raw value's own bit width, past the DBC range
      const Status status = can::encode_signal(signal.layout, value, frame, &clamped);
      if (!status.ok())
        throw ToolError(std::string(binding_.message_name(m)) + "." + binding_.signal_name(s) +
                        ": cannot encode " + std::to_string(value) + ": " + reason(status));
      moved += clamped ? 1 : 0;
    }
  }
  return moved;
}

void SensorFrames::protect(uint32_t i, can::CanFrame& frame) {
  const uint32_t m = messages_[i];
  if (!binding_.has_e2e(m)) return;
  // Checked in the constructor: the configuration fits the frame, so this cannot fail.
  can::e2e_p05_protect(binding_.messages[m].e2e, &protect_[m], can::payload_of(frame));
}

}  // namespace flipnet::tools::latency

#include "tools/can_peer/sensor_frames.h"

#include "runtime/can/signal_codec.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

std::string reason(const Status& status) {
  char text[160];
  return format_status(status, text, sizeof text);
}

}  // namespace

can::CanFrame BusMessage::empty_frame() const {
  can::CanFrame frame{};
  frame.id = id;
  frame.extended = extended ? 1 : 0;
  frame.fd = fd ? 1 : 0;
  frame.length = length;
  return frame;
}

SensorFrames::SensorFrames(std::vector<BusMessage> messages)
    : messages_(std::move(messages)), protect_(messages_.size()) {
  for (const BusMessage& message : messages_) {
    if (!message.e2e) continue;
    can::CanFrame frame = message.empty_frame();
    can::E2eP05ProtectState scratch;
    const Status status = can::e2e_p05_protect(*message.e2e, &scratch, can::payload_of(frame));
    if (!status.ok()) throw ToolError(message.name + ": E2E protect: " + reason(status));
  }
}

uint32_t SensorFrames::encode(const float* observation, size_t size, can::CanFrame* frames) const {
  uint32_t clamped_values = 0;
  for (uint32_t i = 0; i < count(); ++i) {
    const BusMessage& message = messages_[i];
    can::CanFrame& frame = frames[i];
    frame = message.empty_frame();
    for (const BoundSignalLayout& s : message.signals) {
      if (s.index >= size)
        throw ToolError(message.name + "." + s.name + ": bound to value " +
                        std::to_string(s.index + 1) + " of an observation of " +
                        std::to_string(size));
      const double value = observation[s.index];
      bool clamped = false;
      const Status status = can::encode_signal(s.layout, value, frame, &clamped);
      if (!status.ok())
        throw ToolError(message.name + "." + s.name + ": cannot encode " + std::to_string(value) +
                        ": " + reason(status));
      clamped_values += clamped ? 1 : 0;
    }
  }
  return clamped_values;
}

void SensorFrames::protect(uint32_t i, can::CanFrame& frame) {
  const BusMessage& message = messages_[i];
  if (!message.e2e) return;
  // Checked in the constructor: the configuration fits the frame, so this cannot fail.
  can::e2e_p05_protect(*message.e2e, &protect_[i], can::payload_of(frame));
}

std::vector<can::CanFrame> SensorFrames::next_frames(const std::vector<float>& observation) {
  std::vector<can::CanFrame> frames(count());
  clamped_ += encode(observation.data(), observation.size(), frames.data());
  for (uint32_t i = 0; i < count(); ++i) protect(i, frames[i]);
  return frames;
}

}  // namespace flipnet::tools

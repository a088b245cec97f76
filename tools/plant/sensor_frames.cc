#include "tools/plant/sensor_frames.h"

#include "runtime/can/signal_codec.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools::plant {
namespace {

std::string reason(const Status& status) {
  char text[160];
  return format_status(status, text, sizeof text);
}

}  // namespace

SensorFrames::SensorFrames(const std::vector<BusMessage>& sensors)
    : sensors_(sensors), protect_(sensors.size()) {}

std::vector<can::CanFrame> SensorFrames::encode(const std::vector<float>& observation) {
  std::vector<can::CanFrame> frames;
  for (size_t m = 0; m < sensors_.size(); ++m) {
    const BusMessage& message = sensors_[m];
    can::CanFrame frame = message.empty_frame();
    for (const BoundSignalLayout& s : message.signals) {
      bool clamped = false;  // a value beyond the DBC range goes out as its end, as on a vehicle
      const Status status = can::encode_signal(s.layout, observation.at(s.index), frame, &clamped);
      if (!status.ok())
        throw ToolError(message.name + "." + s.name + ": cannot encode " +
                        std::to_string(observation.at(s.index)) + ": " + reason(status));
      if (clamped) ++clamped_;
    }
    if (message.e2e) {
      const Status status =
          can::e2e_p05_protect(*message.e2e, &protect_[m], can::payload_of(frame));
      if (!status.ok()) throw ToolError(message.name + ": E2E protect: " + reason(status));
    }
    frames.push_back(frame);
  }
  return frames;
}

}  // namespace flipnet::tools::plant

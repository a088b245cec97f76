// The sensor side of a CAN binding, as the test peers send it (flipnet-latency --can from the
// blob's own binding, flipnet-plant from the DBC and its flags): an observation -> one frame per
// sensor message, each bound signal encoded with the runtime's codec (rounded to its factor, a
// value beyond the DBC range clamped to its end, as a vehicle's sensor would send it), and E2E
// Profile 05 applied to a frame just before it is sent. The E2E counters run on across
// observations, so the ECU's check never sees a repeat.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "runtime/can/can_frame.h"
#include "runtime/can/e2e_profile05.h"
#include "runtime/can/signal_layout.h"

namespace flipnet::tools {

struct BoundSignalLayout {
  std::string name;
  size_t index = 0;  // observation or action component
  can::SignalLayout layout{};
};

// A message of a binding as a peer on the bus sees it.
struct BusMessage {
  std::string name;
  uint32_t id = 0;
  bool extended = false;
  bool fd = false;
  uint8_t length = 0;
  std::vector<BoundSignalLayout> signals;  // in DBC order
  std::optional<can::E2eP05Config> e2e;

  bool matches(const can::CanFrame& frame) const {
    return frame.id == id && (frame.extended != 0) == extended;
  }
  can::CanFrame empty_frame() const;  // id, flags, length set; payload zero
};

class SensorFrames {
 public:
  // The messages in send order. Throws ToolError if a message's E2E configuration does not fit
  // its frame.
  explicit SensorFrames(std::vector<BusMessage> messages);

  uint32_t count() const { return static_cast<uint32_t>(messages_.size()); }
  const BusMessage& message(uint32_t i) const { return messages_[i]; }

  // Encodes `observation` (`size` values) into count() frames in send order, without E2E.
  // Returns how many values lay outside their signal's range and went out as its end. Throws
  // ToolError if the codec refuses a value or a signal's index is past `size`.
  uint32_t encode(const float* observation, size_t size, can::CanFrame* frames) const;

  // E2E Profile 05 on frame i (its message's counter advances); no-op without E2E.
  void protect(uint32_t i, can::CanFrame& frame);

  // encode and protect in one: the frames to send now. The values clamped add to clamped_count().
  std::vector<can::CanFrame> next_frames(const std::vector<float>& observation);
  uint64_t clamped_count() const { return clamped_; }

 private:
  std::vector<BusMessage> messages_;
  std::vector<can::E2eP05ProtectState> protect_;
  uint64_t clamped_ = 0;
};

}  // namespace flipnet::tools

// The sensor side of a blob's own CAN binding, for --can: an observation row -> one frame per
// receive message, each bound signal encoded with the runtime's codec after its value is put
// inside the signal's DBC range (so the ECU's input check passes), and E2E Profile 05 applied
// just before sending. The trigger message goes last: the ECU starts its cycle on it.
#pragma once

#include <cstdint>
#include <vector>

#include "runtime/can/can_frame.h"
#include "runtime/can/e2e_profile05.h"
#include "runtime/can/io_binding.h"
#include "runtime/can/io_section_format.h"

namespace flipnet::tools::latency {

class SensorFrames {
 public:
  // The binding's receive messages, `trigger` (a receive message) last. Throws ToolError if a
  // message's E2E configuration does not fit its frame.
  SensorFrames(const can::IoBinding& binding, uint32_t trigger);

  uint32_t count() const { return static_cast<uint32_t>(messages_.size()); }
  uint32_t message(uint32_t i) const { return messages_[i]; }  // binding index, send order

  // Encodes `row` (obs_dim values) into count() frames in send order, without E2E. Returns how
  // many values lay outside their signal's range and were moved to its end. Throws ToolError if
  // the codec refuses a value.
  uint32_t encode(const float* row, can::CanFrame* frames) const;

  // E2E Profile 05 on frame i of a row (its message's counter advances); no-op without E2E.
  void protect(uint32_t i, can::CanFrame& frame);

 private:
  const can::IoBinding& binding_;
  std::vector<uint32_t> messages_;
  can::E2eP05ProtectState protect_[blob::kMaxIoMessages] = {};
};

}  // namespace flipnet::tools::latency

// The plant's send side: an observation -> one frame per sensor message, each --obs signal
// encoded with the runtime's codec (rounded to its factor, clamped to its range) and the frame
// E2E-protected when --e2e names its message. The E2E counters run on across runs, as a
// vehicle's would, so the ECU's check never sees a repeat.
#pragma once

#include <cstdint>
#include <vector>

#include "runtime/can/can_frame.h"
#include "runtime/can/e2e_profile05.h"
#include "tools/plant/bus_binding.h"

namespace flipnet::tools::plant {

class SensorFrames {
 public:
  explicit SensorFrames(const std::vector<BusMessage>& sensors);

  // obs_dim values (finite: the plant's observation). Throws ToolError if the codec refuses one.
  std::vector<can::CanFrame> encode(const std::vector<float>& observation);
  // Observation values that lay outside their signal's range and went out as its end.
  uint64_t clamped_count() const { return clamped_; }

 private:
  const std::vector<BusMessage>& sensors_;
  std::vector<can::E2eP05ProtectState> protect_;
  uint64_t clamped_ = 0;
};

}  // namespace flipnet::tools::plant

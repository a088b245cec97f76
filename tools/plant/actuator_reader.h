// The plant's receive side for actions: frames of the actuator messages -> the decoded --act
// signals, each frame E2E-checked when --e2e names its message (only OK and OKSOMELOST pass, as
// in the runtime's ObservationSlots). It remembers which messages arrived since the last
// start_cycle(), so the lock step can tell a complete answer from a partial one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/can/can_frame.h"
#include "runtime/can/e2e_profile05.h"
#include "tools/plant/bus_binding.h"

namespace flipnet::tools::plant {

enum class ActuatorVerdict { kNotActuator, kAccepted, kE2eRejected };

class ActuatorReader {
 public:
  ActuatorReader(const std::vector<BusMessage>& actuators, size_t action_dim);

  // Throws ToolError for a frame of an actuator id with another length or frame kind.
  ActuatorVerdict accept(const can::CanFrame& frame);

  void start_cycle();     // forget which messages arrived
  bool complete() const;  // every actuator message accepted since start_cycle()
  // "LK_SteerCmd (E2E WRONGSEQUENCE)": the messages still missing, for a timeout message.
  std::string missing() const;
  const std::vector<float>& action() const { return action_; }  // last accepted values
  uint64_t e2e_rejections() const { return rejected_; }

 private:
  const std::vector<BusMessage>& actuators_;
  std::vector<can::E2eP05CheckState> check_;
  std::vector<bool> arrived_;
  std::vector<bool> rejected_this_cycle_;
  std::vector<float> action_;
  uint64_t rejected_ = 0;
};

// AUTOSAR's name of a Profile 05 check status ("OK", "WRONGSEQUENCE", ...).
const char* e2e_status_name(can::E2eP05Status status);

}  // namespace flipnet::tools::plant

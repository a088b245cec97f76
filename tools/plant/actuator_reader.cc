#include "tools/plant/actuator_reader.h"

#include "runtime/can/signal_codec.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools::plant {

const char* e2e_status_name(can::E2eP05Status status) {
  switch (status) {
    case can::E2eP05Status::kOk:
      return "OK";
    case can::E2eP05Status::kNoNewData:
      return "NONEWDATA";
    case can::E2eP05Status::kError:
      return "ERROR";
    case can::E2eP05Status::kRepeated:
      return "REPEATED";
    case can::E2eP05Status::kOkSomeLost:
      return "OKSOMELOST";
    case can::E2eP05Status::kWrongSequence:
      return "WRONGSEQUENCE";
  }
  return "unknown";
}

ActuatorReader::ActuatorReader(const std::vector<BusMessage>& actuators, size_t action_dim)
    : actuators_(actuators),
      check_(actuators.size()),
      arrived_(actuators.size(), false),
      rejected_this_cycle_(actuators.size(), false),
      action_(action_dim, 0.0f) {}

ActuatorVerdict ActuatorReader::accept(const can::CanFrame& frame) {
  for (size_t m = 0; m < actuators_.size(); ++m) {
    const BusMessage& message = actuators_[m];
    if (!message.matches(frame)) continue;
    if ((frame.fd != 0) != message.fd || frame.length != message.length)
      throw ToolError(message.name + ": a frame of " + std::to_string(frame.length) + " bytes" +
                      (frame.fd ? " (CAN FD)" : "") + " arrived; the DBC says " +
                      std::to_string(message.length) + (message.fd ? " (CAN FD)" : ""));
    const ByteSpan payload = can::payload_of(frame);
    if (message.e2e) {
      const bool checked = can::e2e_p05_check(*message.e2e, &check_[m], payload, true).ok();
      const can::E2eP05Status s = check_[m].status;
      if (!checked || (s != can::E2eP05Status::kOk && s != can::E2eP05Status::kOkSomeLost)) {
        ++rejected_;
        rejected_this_cycle_[m] = true;
        return ActuatorVerdict::kE2eRejected;
      }
    }
    for (const BoundSignalLayout& s : message.signals) {
      double physical = 0.0;
      if (!can::decode_signal(s.layout, payload, &physical).ok())
        throw ToolError(message.name + "." + s.name + ": cannot decode the signal");
      action_[s.index] = static_cast<float>(physical);
    }
    arrived_[m] = true;
    return ActuatorVerdict::kAccepted;
  }
  return ActuatorVerdict::kNotActuator;
}

void ActuatorReader::start_cycle() {
  arrived_.assign(actuators_.size(), false);
  rejected_this_cycle_.assign(actuators_.size(), false);
}

bool ActuatorReader::complete() const {
  for (bool a : arrived_)
    if (!a) return false;
  return true;
}

std::string ActuatorReader::missing() const {
  std::string text;
  for (size_t m = 0; m < actuators_.size(); ++m) {
    if (arrived_[m]) continue;
    text += (text.empty() ? "" : ", ") + actuators_[m].name;
    if (rejected_this_cycle_[m])
      text += std::string(" (refused by its E2E check: ") + e2e_status_name(check_[m].status) + ")";
  }
  return text;
}

}  // namespace flipnet::tools::plant

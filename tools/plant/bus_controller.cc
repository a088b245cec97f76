#include "tools/plant/bus_controller.h"

#include <string>

#include "tools/common/tool_error.h"

namespace flipnet::tools::plant {
namespace {

std::string milliseconds(int64_t ns) {
  return std::to_string(ns / 1000000) + " ms";
}

std::string seconds(int64_t ns) {
  return std::to_string(ns / 1000000000) + " s";
}

}  // namespace

BusController::BusController(const BusBinding& binding, FrameTransport& transport, BusTiming timing)
    : binding_(binding),
      transport_(transport),
      timing_(timing),
      sensors_(binding.sensors),
      actuators_(binding.actuators, binding.action_dim) {}

std::string BusController::where() const {
  return "run " + std::to_string(runs_.size()) + ", step " + std::to_string(step_);
}

std::optional<EcuStatus> BusController::take(const can::CanFrame& frame) {
  if (binding_.status.message.matches(frame)) {
    last_status_ = decode_ecu_status(binding_.status, frame);
    return last_status_;
  }
  actuators_.accept(frame);  // keeps the E2E counter in step even outside an answer
  return std::nullopt;
}

void BusController::drain() {
  while (const auto frame = transport_.receive(transport_.now_ns() - 1)) take(*frame);
}

std::optional<EcuStatus> BusController::exchange(const std::vector<float>& observation) {
  drain();
  actuators_.start_cycle();
  for (const can::CanFrame& frame : sensors_.next_frames(observation)) transport_.send(frame);
  const int64_t deadline = transport_.now_ns() + timing_.reply_timeout_ns;
  while (const auto frame = transport_.receive(deadline)) {
    if (const auto status = take(*frame)) return status;
  }
  return std::nullopt;
}

void BusController::reset() {
  runs_.emplace_back();
  started_ = false;
  step_ = 0;
  bool seen = false;
  const int64_t deadline = transport_.now_ns() + timing_.ready_timeout_ns;
  while (true) {
    const auto frame = transport_.receive(deadline);
    if (!frame && !seen)
      throw ToolError(where() + ": no " + status_name() + " frame within " +
                      seconds(timing_.ready_timeout_ns) + "; is the ECU running on the bus?");
    if (!frame)
      throw ToolError(where() + ": the ECU still reports RUN " + seconds(timing_.ready_timeout_ns) +
                      " after the plant went silent (it should go DEGRADED on stale input)");
    const auto status = take(*frame);
    if (!status) continue;
    seen = true;
    if (!status->running()) return;
    ++runs_.back().wait_statuses;
  }
}

std::vector<float> BusController::act(const std::vector<float>& observation) {
  if (observation.size() != binding_.obs_dim)
    throw ToolError("internal: an observation of " + std::to_string(observation.size()) +
                    " values for " + std::to_string(binding_.obs_dim) + " --obs signals");
  if (runs_.empty()) reset();
  const std::string reply_timeout = milliseconds(timing_.reply_timeout_ns);
  if (!started_) {
    const int64_t deadline = transport_.now_ns() + timing_.ready_timeout_ns;
    while (true) {
      const auto status = exchange(observation);
      if (!status)
        throw ToolError(where() + ": no " + status_name() + " frame within " + reply_timeout +
                        " of the sensor frames, while waiting for RUN");
      if (status->running() && actuators_.complete()) break;
      ++runs_.back().warmup_cycles;
      if (transport_.now_ns() > deadline)
        throw ToolError(where() + ": the ECU did not reach RUN within " +
                        seconds(timing_.ready_timeout_ns) + " (" +
                        std::to_string(runs_.back().warmup_cycles) + " cycles, last state " +
                        ecu_state_name(status->state) + ")");
    }
    started_ = true;
  } else {
    const auto status = exchange(observation);
    if (!status)
      throw ToolError(where() + ": no " + status_name() + " frame within " + reply_timeout +
                      " of the sensor frames" +
                      (actuators_.complete() ? "" : " (nor " + actuators_.missing() + ")"));
    if (!actuators_.complete())
      throw ToolError(where() + ": " + status_name() + " (state " + ecu_state_name(status->state) +
                      ") came without " + actuators_.missing());
    if (!status->running()) ++runs_.back().non_run_cycles;
  }
  ++step_;
  return actuators_.action();
}

}  // namespace flipnet::tools::plant

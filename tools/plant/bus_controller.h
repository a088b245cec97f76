// The ECU on the bus as a flipnet-sim Controller, so run_closed_loop() computes noise, initial
// state, cost and action fluctuation exactly as it does in process (docs/plant.md, lock step):
// - reset(): silent until a status frame reports a state other than RUN (between runs: the ECU
//   saw its input go stale, went DEGRADED and reset its window);
// - act(obs) at step 0: sends obs and waits for the answer, again and again, until the status
//   says RUN; the ECU's window then holds only copies of obs, as pad-first padding would;
// - act(obs) later: sends obs, waits for the actuator frames and the status frame that follow,
//   and returns the actuator signals, whatever the state (non-RUN cycles are counted).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "tools/can_peer/sensor_frames.h"
#include "tools/plant/actuator_reader.h"
#include "tools/plant/bus_binding.h"
#include "tools/plant/bus_counters.h"
#include "tools/plant/ecu_status.h"
#include "tools/plant/frame_transport.h"
#include "tools/sim/controller.h"

namespace flipnet::tools::plant {

struct BusTiming {
  int64_t reply_timeout_ns = 1000000000;   // send -> status frame
  int64_t ready_timeout_ns = 10000000000;  // silent -> non-RUN, and step 0 -> RUN
};

class BusController : public sim::Controller {
 public:
  // `binding` and `transport` must outlive the controller.
  BusController(const BusBinding& binding, FrameTransport& transport, BusTiming timing);

  void reset() override;
  std::vector<float> act(const std::vector<float>& observation) override;

  const std::vector<RunBusCounts>& runs() const { return runs_; }
  const std::optional<EcuStatus>& last_status() const { return last_status_; }
  uint64_t actuator_e2e_rejections() const { return actuators_.e2e_rejections(); }
  uint64_t clamped_observations() const { return sensors_.clamped_count(); }

 private:
  // Routes one received frame; returns the status if it was the status frame.
  std::optional<EcuStatus> take(const can::CanFrame& frame);
  void drain();  // what is already queued belongs to no answer of ours
  // Sends the sensor frames, then waits for the status frame; nullopt status only on timeout.
  std::optional<EcuStatus> exchange(const std::vector<float>& observation);
  std::string where() const;  // "run 2, step 17"
  std::string status_name() const { return binding_.status.message.name; }

  const BusBinding& binding_;
  FrameTransport& transport_;
  BusTiming timing_;
  SensorFrames sensors_;
  ActuatorReader actuators_;
  std::vector<RunBusCounts> runs_;
  std::optional<EcuStatus> last_status_;
  bool started_ = false;  // the ECU answered step 0 in RUN
  uint64_t step_ = 0;
};

}  // namespace flipnet::tools::plant

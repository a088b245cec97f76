// A stand-in for flipnet-ecu in trigger mode, in process: the runtime's ObservationSlots,
// Policy and ActionFrames on an exported blob, with the lead's state machine. A sensor frame
// the slots take triggers a cycle; without one it cycles on its period (the timeout). A cycle:
// stale input -> DEGRADED (INIT before any input), window reset; fresh input -> step the policy,
// and after K good cycles RUN with the policy's action (before: the safe action 0). Then the
// action frames and the status frame, packed by hand from the fixed FLIPNET_Status layout.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ports/linux/loaded_policy.h"
#include "runtime/can/action_frames.h"
#include "runtime/can/io_binding.h"
#include "runtime/can/observation_slots.h"

namespace flipnet::tools::plant::testing {

// Each is the 1-based count of RUN cycles triggered by a sensor frame at which the fault
// happens once (RUN cycle n answers step n - 1 of the first run); 0 = never.
struct FakeEcuFaults {
  uint64_t mute_from = 0;  // sends nothing from then on
  uint64_t drop_actuators_at = 0;
  uint64_t corrupt_actuators_at = 0;
  uint64_t degraded_at = 0;  // answer DEGRADED with the safe action, window kept
};

struct FakeEcuOptions {
  int64_t period_ns = 50000000;
  uint32_t good_cycles_to_run = 4;      // K
  bool reset_slots_on_degraded = true;  // on entering DEGRADED, E2E CheckInit included
  bool degrades_on_stale = true;        // false: an ECU stuck in RUN
  bool mute = false;                    // sends nothing at all
  uint32_t status_id = 0x700;
  FakeEcuFaults faults;
};

class FakeEcu {
 public:
  FakeEcu(const std::string& blob_path, FakeEcuOptions options);

  // A frame from the plant; appends what the ECU sends in answer.
  void receive(const can::CanFrame& frame, int64_t now_ns, std::vector<can::CanFrame>& out);
  // A timeout cycle, due at next_cycle_ns().
  void cycle(int64_t now_ns, std::vector<can::CanFrame>& out);
  int64_t next_cycle_ns() const { return next_cycle_ns_; }

  uint64_t cycles() const { return alive_; }
  uint64_t degraded_entries() const { return degraded_entries_; }

 private:
  enum State : uint8_t { kInit = 0, kWarmup = 1, kRun = 2, kDegraded = 3 };
  void send(float* action, std::vector<can::CanFrame>& out);

  FakeEcuOptions options_;
  linux_port::LoadedPolicy loaded_;
  can::IoBinding io_;
  can::ObservationSlots slots_;
  can::ActionFrames sender_;
  State state_ = kInit;
  uint32_t good_ = 0;
  uint64_t alive_ = 0;
  uint64_t triggered_run_cycles_ = 0;
  uint64_t stale_cycles_ = 0;
  uint64_t degraded_entries_ = 0;
  int64_t next_cycle_ns_ = 0;
  bool triggered_ = false;
};

}  // namespace flipnet::tools::plant::testing

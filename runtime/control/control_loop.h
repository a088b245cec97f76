// One ECU control cycle, without any OS: drain the receive queue into the observation slots,
// judge the inputs, step the policy, check the deadline, send the policy's or the safe action,
// then the status frame. The port decides when a cycle runs (a periodic timer or a trigger
// frame); this class decides what it does. After init nothing allocates, locks, blocks or logs:
// events go to an EventRing for a reporter thread. The object is large (the statistics'
// histograms): give it static storage.
#pragma once

#include <cstdint>

#include "runtime/can/action_frames.h"
#include "runtime/can/io_binding.h"
#include "runtime/can/observation_slots.h"
#include "runtime/control/can_transport.h"
#include "runtime/control/event_ring.h"
#include "runtime/control/input_check.h"
#include "runtime/control/loop_config.h"
#include "runtime/control/loop_event.h"
#include "runtime/control/loop_statistics.h"
#include "runtime/control/supervisor.h"
#include "runtime/policy.h"
#include "runtime/status.h"

namespace flipnet::control {

using LoopEventRing = EventRing<LoopEvent, 256>;

struct DrainResult {
  uint32_t frames = 0;
  bool triggered = false;  // a frame of the trigger message was accepted
  int64_t trigger_ns = 0;  // the first such frame's arrival
};

class ControlLoop {
 public:
  ControlLoop() = default;
  ControlLoop(const ControlLoop&) = delete;
  ControlLoop& operator=(const ControlLoop&) = delete;
  ~ControlLoop() = default;

  // Checks `config` against the policy's model and the binding (fixed safe values inside the
  // action signals' ranges, a status id that is valid and not bound, a receive trigger). Every
  // reference must outlive the loop; `events` may be null.
  Status init(Policy& policy, const can::IoBinding& binding, const LoopConfig& config,
              CanTransport& transport, Clock& clock, LoopEventRing* events);

  DrainResult drain();
  // The rest of a cycle whose deadline counts from start_ns (its grid point, or the trigger
  // frame's arrival) and which woke at woke_ns. Call drain() first.
  void run_cycle(int64_t start_ns, int64_t woke_ns);
  // Periodic mode: the grid points an overrun made the port skip.
  void note_skipped_periods(uint64_t skipped, int64_t now_ns);
  // Trigger mode: the cycle about to run had no trigger within the period. That cycle sends the
  // safe action and does not step (a held observation must not enter the window twice), but
  // keeps state and window: only the inputs' own timeouts make them stale.
  void note_timeout_cycle() {
    ++stats_.timeout_cycles;
    trigger_missing_ = true;
  }
  // Shutdown: the status frame, then the safe action, the last frames this loop sends.
  void send_final_safe_action();
  // Opens the time-in-state accounting at the driver's start (INIT counts from there).
  void begin(int64_t start_ns);
  // Closes the time-in-state accounting at end_ns.
  void finish(int64_t end_ns);

  EcuState state() const { return supervisor_.state(); }
  const LoopConfig& config() const { return config_; }
  const LoopStatistics& statistics() const { return stats_; }
  const InputCheck& input_check() const { return input_check_; }
  const can::ObservationSlots& slots() const { return slots_; }

 private:
  Status check_config(const LoopConfig& config) const;
  void send_action(Span<const float> action);
  void send_status();
  void emit(const LoopEvent& event);
  void account_time(int64_t now_ns);
  void note_miss(uint64_t cycle, int64_t start_ns, int64_t late_ns);

  static constexpr uint64_t kMissEventCycles = 64;

  Policy* policy_ = nullptr;
  const can::IoBinding* binding_ = nullptr;
  CanTransport* transport_ = nullptr;
  Clock* clock_ = nullptr;
  LoopEventRing* events_ = nullptr;
  LoopConfig config_;
  uint32_t action_dim_ = 0;
  uint32_t obs_len_ = 1;

  can::ObservationSlots slots_;
  can::ActionFrames action_frames_;
  InputCheck input_check_;
  Supervisor supervisor_;
  LoopStatistics stats_;

  ReceivedFrame rx_[16] = {};
  can::CanFrame tx_[blob::kMaxIoMessages] = {};
  float action_[blob::kMaxIoSignals] = {};
  float safe_[blob::kMaxIoSignals] = {};
  float last_policy_[blob::kMaxIoSignals] = {};
  bool has_policy_action_ = false;
  bool trigger_missing_ = false;
  bool has_miss_event_ = false;
  uint64_t last_miss_event_cycle_ = 0;
  uint64_t pending_misses_ = 0;
  int64_t pending_worst_late_ns_ = 0;
  uint8_t alive_ = 0;
  int64_t last_time_ns_ = 0;
  bool timing_started_ = false;
};

}  // namespace flipnet::control

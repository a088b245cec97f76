// What the control loop is told at start (flipnet-ecu's options, docs/ecu.md). Checked by
// ControlLoop::init against the model and its binding; nothing here changes after start.
#pragma once

#include <cstdint>

#include "runtime/can/io_binding.h"
#include "runtime/control/safe_action.h"
#include "runtime/control/supervisor.h"

namespace flipnet::control {

struct LoopConfig {
  int64_t deadline_ns = 5000000;  // the action must be ready this long after the cycle's start
  int64_t stale_ns = 0;           // > 0: one freshness limit for every input; 0: the blob's
  SafeAction safe_action;
  SupervisorConfig supervisor;
  uint32_t e2e_fault_limit = 3;    // rejected frames of one message in a row that are a fault
  uint32_t max_drain_frames = 64;  // frames read per cycle at most (the rest wait a cycle)
  uint32_t trigger_message = can::kNoMessage;  // receive message whose arrival starts a cycle
  bool send_status = false;
  uint32_t status_id = 0;
  bool status_extended = false;
};

}  // namespace flipnet::control

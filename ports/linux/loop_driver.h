// When the control loop runs, on Linux: on an absolute CLOCK_MONOTONIC grid (clock_nanosleep with
// TIMER_ABSTIME; overruns skip grid points and are counted), or on the arrival of a trigger frame
// (ppoll on the socket, with the period as a timeout so silent sensors still get a cycle that
// sees them stale). Stops on a signal (stop_signal.h) or after a duration. The only waits are
// these two calls; everything between them is ControlLoop's bounded cycle.
#pragma once

#include <cstdint>

#include "ports/linux/can_socket.h"
#include "runtime/control/control_loop.h"

namespace flipnet::linux_port {

struct DriverConfig {
  int64_t period_ns = 10000000;  // periodic: the grid; triggered: the longest wait for a trigger
  bool triggered = false;
  int64_t duration_ns = 0;                 // 0: until a stop signal
  uint64_t fault_mark_after_cycles = 100;  // page faults count from this cycle on (warm-up done)
};

struct DriverResult {
  int64_t start_ns = 0;
  int64_t end_ns = 0;
  long page_faults_after_warmup = -1;  // minor + major faults of the loop thread, -1 if unread
  bool stopped_by_signal = false;
  int error = 0;                 // errno of a wait that failed (the loop stopped on it), else 0
  const char* failed_call = "";  // "clock_nanosleep" or "ppoll"
};

// `socket` is only waited on (ppoll, trigger mode); its frames reach the loop through the
// loop's CanTransport.
DriverResult run_control_loop(control::ControlLoop& loop, const CanSocket& socket,
                              const DriverConfig& config);

}  // namespace flipnet::linux_port

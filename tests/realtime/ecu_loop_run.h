// flipnet-ecu's loop, in this process: the start-up of tools/ecu/main.cc (the blob through
// LoadedPolicy with its self-test, the binding, plan_ecu and make_loop_config from the command
// line's arguments, ControlLoop::init, the EventReporter thread, apply_realtime_setup's mlockall)
// and then the same ports/linux loop driver on its CLOCK_MONOTONIC grid for --duration-s, the
// final safe action, finish and the reporter's stop. Only the bus is a SensorFeed. Heap calls are
// counted, in every thread, from the end of init (the driver's first call) to the end of the run
// (finish, the reporter thread still running).
#pragma once

#include <cstdint>

#include "runtime/control/loop_statistics.h"
#include "tests/realtime/sensor_feed.h"

namespace flipnet::tools::ecu::testing {

struct EcuLoopRunConfig {
  uint64_t periods = 100000;  // --duration-s is this many periods
  int64_t period_us = 100;    // flipnet-ecu's shortest --period-us
  // Called with the feed before the run starts (after init and mlockall): counter tests set a
  // hook on it.
  void (*prepare)(SensorFeed& feed, void* context) = nullptr;
  void* prepare_context = nullptr;
};

struct EcuLoopRun {
  uint64_t heap_allocations = 0;  // from the end of init to the end of the run
  uint64_t heap_frees = 0;
  long page_faults_after_warmup = -1;  // the driver's own figure (getrusage of the loop thread)
  bool memory_locked = false;          // apply_realtime_setup's mlockall succeeded
  const char* heap_method = "";
  double wall_s = 0.0;  // the driver's start to end
  int driver_error = 0;
  control::LoopStatistics statistics;
};

// The model is models/lane-keeping/flipnet.flip, the blob scripts/demo.sh runs.
EcuLoopRun run_ecu_loop(const EcuLoopRunConfig& config);

}  // namespace flipnet::tools::ecu::testing

#include "tests/realtime/ecu_loop_run.h"

#include <sys/prctl.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <memory>
#include <thread>

#include "ports/linux/heap_call_counter.h"
#include "ports/linux/loaded_policy.h"
#include "ports/linux/loop_driver.h"
#include "ports/linux/monotonic_clock.h"
#include "ports/linux/realtime_setup.h"
#include "ports/linux/stop_signal.h"
#include "runtime/control/control_loop.h"
#include "tools/ecu/ecu_options.h"
#include "tools/ecu/event_reporter.h"

namespace flipnet::tools::ecu::testing {
namespace {

namespace ecu = tools::ecu;
namespace lp = linux_port;

// Returns once the reporter thread is in its loop: with the ring filled, a push succeeds again
// only after the reporter popped. (ASan's start of a thread allocates in that thread, which
// could otherwise land in the count; the events, skipped periods of 0, print nothing.)
void wait_for_reporter(control::LoopEventRing& events) {
  control::LoopEvent nothing;
  nothing.kind = control::LoopEventKind::kSkippedPeriods;
  while (events.push(nothing)) {
  }
  while (!events.push(nothing)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

}  // namespace

EcuLoopRun run_ecu_loop(const EcuLoopRunConfig& run_config) {
  ecu::EcuArguments a;
  a.model = FLIPNET_SOURCE_DIR "/models/lane-keeping/flipnet.flip";
  a.can = "feed";  // never opened: the SensorFeed is the bus
  a.period_us = run_config.period_us;
  a.status_id = "0x700";  // the status frame goes out every cycle too
  a.quiet = true;         // the reporter's fault texts are std::strings: its thread would allocate
  a.duration_s = static_cast<double>(run_config.periods * run_config.period_us) * 1e-6;
  const ecu::EcuPlan plan = ecu::plan_ecu(a);
  REQUIRE(lp::install_stop_signal_handlers());

  lp::LoadedPolicy loaded;
  char error[512];
  REQUIRE(loaded.load(a.model.c_str(), true, error, sizeof error));
  can::IoBinding binding;
  REQUIRE(prepare_io_binding(loaded.view(), loaded.model(), &binding).ok());
  const control::LoopConfig config =
      ecu::make_loop_config(plan, binding, loaded.model().action_dim);
  SensorFeed feed(binding);
  lp::CanSocket socket;  // never opened: the periodic driver does not touch it
  lp::MonotonicClock clock;
  // main.cc keeps these two in static storage (the loop is ~200 KiB); one per run here.
  const auto loop = std::make_unique<control::ControlLoop>();
  const auto events = std::make_unique<control::LoopEventRing>();
  REQUIRE(loop->init(loaded.policy(), binding, config, feed, clock, events.get()).ok());

  ecu::EventReporter reporter(*events, binding, loop->input_check(), a.quiet);
  reporter.start(lp::monotonic_ns());
  wait_for_reporter(*events);
  const lp::RealtimeResult realtime = lp::apply_realtime_setup(lp::RealtimeRequest{});
  // Without SCHED_FIFO a sleep may end up to 50 us late (the default timer slack), half this
  // period: ask for the exact wake a real-time thread gets.
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  if (run_config.prepare != nullptr) run_config.prepare(feed, run_config.prepare_context);

  lp::DriverConfig driver;
  driver.period_ns = plan.period_ns;
  driver.duration_ns = plan.duration_ns;
  lp::start_counting_heap_calls();
  const lp::DriverResult result = lp::run_control_loop(*loop, socket, driver);
  loop->send_final_safe_action();
  loop->finish(result.end_ns);
  const lp::HeapCallCount heap = lp::stop_counting_heap_calls();
  reporter.stop();  // shutdown: the thread's exit frees its std::thread state (one free)

  EcuLoopRun run;
  run.heap_allocations = heap.allocations;
  run.heap_frees = heap.frees;
  run.page_faults_after_warmup = result.page_faults_after_warmup;
  run.memory_locked = realtime.memory_locked;
  run.heap_method = lp::heap_call_counter_method();
  run.wall_s = static_cast<double>(result.end_ns - result.start_ns) * 1e-9;
  run.driver_error = result.error;
  run.statistics = loop->statistics();
  return run;
}

}  // namespace flipnet::tools::ecu::testing

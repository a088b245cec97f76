// flipnet-ecu: the ECU firmware. Loads a blob with its CAN binding, then every control period
// (or on each trigger frame) reads the newest observations from the bus, runs the policy within a
// deadline and sends the actions, falling back to the safe action whenever it cannot vouch for
// the result (docs/ecu.md). Everything that can fail is checked before the first cycle; the loop
// itself (runtime/control, ports/linux/loop_driver) allocates, locks and logs nothing.
// Errors: "flipnet-ecu: error: ..." and exit status 1.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <vector>

#include "ports/linux/can_socket.h"
#include "ports/linux/can_socket_transport.h"
#include "ports/linux/loaded_policy.h"
#include "ports/linux/loop_driver.h"
#include "ports/linux/monotonic_clock.h"
#include "ports/linux/realtime_setup.h"
#include "ports/linux/stop_signal.h"
#include "runtime/can/io_binding.h"
#include "runtime/control/control_loop.h"
#include "tools/common/file_io.h"
#include "tools/common/tool_error.h"
#include "tools/common/tool_main.h"
#include "tools/ecu/ecu_options.h"
#include "tools/ecu/ecu_summary.h"
#include "tools/ecu/event_reporter.h"

namespace {

namespace control = flipnet::control;
namespace ecu = flipnet::tools::ecu;
namespace lp = flipnet::linux_port;
using flipnet::tools::ToolError;

// Static storage: the loop with its histograms is ~200 KiB, locked by mlockall with the rest.
control::ControlLoop g_loop;
control::LoopEventRing g_events;

std::string status_text(const flipnet::Status& status) {
  char buffer[200];
  return flipnet::format_status(status, buffer, sizeof buffer);
}

void open_socket(lp::CanSocket& socket, const std::string& interface,
                 const flipnet::can::IoBinding& binding) {
  std::vector<lp::CanRxId> ids;
  bool needs_fd = false;
  for (uint32_t m = 0; m < binding.message_count; ++m) {
    if (binding.messages[m].fd != 0) needs_fd = true;
    if (binding.is_receive(m))
      ids.push_back({binding.messages[m].id, binding.messages[m].extended != 0});
  }
  lp::CanSocketConfig config;
  config.interface = interface.c_str();
  config.rx_ids = {ids.data(), ids.size()};
  config.needs_fd = needs_fd;
  const lp::CanPortError error = socket.open(config);
  if (!error.ok()) {
    char text[256];
    throw ToolError(std::string("--can: ") + lp::format_can_port_error(error, text, sizeof text));
  }
}

void print_banner(const ecu::EcuPlan& plan, const flipnet::Model& model,
                  const lp::CanSocket& socket) {
  const ecu::EcuArguments& a = plan.arguments;
  std::fprintf(stderr,
               "flipnet-ecu: %s (obs %u x %u, action %u) on %s (%s%s), %s %lld us, deadline "
               "%lld us, safe action %s",
               a.model.c_str(), model.obs_dim, model.obs_len, model.action_dim, a.can.c_str(),
               socket.fd_enabled() ? "CAN FD" : "classic CAN",
               socket.link_state() == lp::CanLinkState::kUp ? "" : ", link down",
               a.trigger.empty() ? "period" : "triggered, timeout",
               static_cast<long long>(a.period_us),
               static_cast<long long>(g_loop.config().deadline_ns / 1000), a.safe_action.c_str());
  if (plan.has_status) std::fprintf(stderr, ", status 0x%X", plan.status_id);
  std::fprintf(stderr, "\n");
}

int run(const ecu::EcuArguments& arguments) {
  const ecu::EcuPlan plan = ecu::plan_ecu(arguments);
  const ecu::EcuArguments& a = plan.arguments;
  // Checked now, not after a run of hours; write_file_atomically checks again at the end.
  flipnet::tools::check_outputs_free({{"--stats-json", a.stats_json}}, a.force);
  if (!lp::install_stop_signal_handlers())
    throw ToolError("cannot install SIGINT/SIGTERM handlers");

  lp::LoadedPolicy loaded;
  char error[512];
  if (!loaded.load(a.model.c_str(), !a.no_self_test, error, sizeof error)) throw ToolError(error);
  flipnet::can::IoBinding binding;
  const flipnet::Status bound = prepare_io_binding(loaded.view(), loaded.model(), &binding);
  if (bound.code == flipnet::ErrorCode::kSectionMissing)
    throw ToolError(a.model + ": the blob has no CAN binding; export it with --dbc, --obs and " +
                    "--act (docs/exporter.md)");
  if (!bound.ok()) throw ToolError(a.model + ": CAN binding: " + status_text(bound));
  const control::LoopConfig config =
      ecu::make_loop_config(plan, binding, loaded.model().action_dim);

  // The loop checks its configuration against the binding before the bus is touched.
  lp::CanSocket socket;
  lp::CanSocketTransport transport(socket);
  lp::MonotonicClock clock;
  const flipnet::Status started =
      g_loop.init(loaded.policy(), binding, config, transport, clock, &g_events);
  if (!started.ok()) throw ToolError("cannot start the loop: " + status_text(started));
  open_socket(socket, a.can, binding);

  ecu::EventReporter reporter(g_events, binding, g_loop.input_check(), a.quiet);
  reporter.start(lp::monotonic_ns());
  lp::RealtimeRequest request;
  request.fifo_priority = static_cast<int>(a.rt_priority);
  request.cpu = static_cast<int>(a.cpu);
  const lp::RealtimeResult realtime = lp::apply_realtime_setup(request);
  for (int i = 0; i < realtime.warning_count; ++i)
    std::fprintf(stderr, "flipnet-ecu: warning: %s\n", realtime.warnings[i]);
  for (const std::string& warning : ecu::timing_warnings(plan, binding, config))
    std::fprintf(stderr, "flipnet-ecu: warning: %s\n", warning.c_str());
  if (!a.quiet) print_banner(plan, loaded.model(), socket);

  lp::DriverConfig driver;
  driver.period_ns = plan.period_ns;
  driver.triggered = !a.trigger.empty();
  driver.duration_ns = plan.duration_ns;
  const lp::DriverResult result = lp::run_control_loop(g_loop, socket, driver);
  g_loop.send_final_safe_action();
  g_loop.finish(result.end_ns);
  reporter.stop();

  const ecu::EcuRun summary{plan, binding, g_loop, socket, result, realtime, g_events.dropped()};
  if (result.stopped_by_signal && !a.quiet)
    std::fprintf(stderr, "flipnet-ecu: signal %d: safe action sent last\n",
                 lp::stop_signal_number());
  if (!a.quiet) std::cout << ecu::summary_text(summary) << std::flush;
  if (!a.stats_json.empty()) {
    flipnet::tools::write_file_atomically(a.stats_json, ecu::summary_json(summary), a.force);
    if (!a.quiet) std::fprintf(stderr, "flipnet-ecu: wrote %s\n", a.stats_json.c_str());
  }
  // A loop that stopped on a failed wait stopped controlling: that is an error, not a success.
  if (result.error != 0) {
    std::fprintf(stderr, "flipnet-ecu: error: %s failed (%s): the loop stopped; safe action sent\n",
                 result.failed_call, lp::errno_text(result.error));
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "flipnet-ecu: the ECU control loop: a FlipNet blob with its CAN binding, run every period "
      "(or on a trigger frame) within a deadline, with a safe action whenever the result cannot "
      "be vouched for"};
  app.footer("States, faults, the status frame and every figure of the summary: docs/ecu.md.");
  ecu::EcuArguments a;
  app.add_option("--model", a.model, "blob (.flip) carrying a CAN binding (flipnet-export --dbc)");
  app.add_option("--can", a.can, "CAN interface, e.g. can0 or vcan0");
  app.add_option("--period-us", a.period_us,
                 "control period, 100-10000000 us (default 10000: 100 Hz); with --trigger the "
                 "longest wait for a trigger before a cycle runs anyway");
  app.add_option("--trigger", a.trigger,
                 "run a cycle on each arrival of this received message (DBC name or id)");
  app.add_option("--deadline-us", a.deadline_us,
                 "the action must be ready this long after the cycle's start (default: half the "
                 "period); else the safe action goes out");
  app.add_option("--stale-ms", a.stale_ms,
                 "an input older than this is stale (default: the blob's per-message timeouts, "
                 "3 x GenMsgCycleTime unless exported with --rx-timeout-ms)");
  app.add_option("--safe-action", a.safe_action,
                 "zero (default) | hold (the last policy action) | v1,v2,... (one per action)");
  app.add_option("--status-id", a.status_id,
                 "send the 8-byte status frame with this id every cycle (ids above 0x7FF are "
                 "29-bit)");
  app.add_option("--recover-cycles", a.recover_cycles,
                 "good cycles in a row that end DEGRADED (default 10)");
  app.add_option("--miss-limit", a.miss_limit,
                 "deadline misses in a row that make the loop DEGRADED (default 3)");
  app.add_option("--e2e-fault-limit", a.e2e_fault_limit,
                 "E2E-rejected frames of one message in a row that are a fault (default 3)");
  app.add_option("--max-drain", a.max_drain, "frames read per cycle at most (default 64)");
  app.add_option("--rt-priority", a.rt_priority, "SCHED_FIFO priority 1-99 (a warning if denied)");
  app.add_option("--cpu", a.cpu, "pin the loop to this CPU (a warning if denied)");
  app.add_option("--duration-s", a.duration_s,
                 "stop after this many seconds (default: on a signal)");
  app.add_option("--stats-json", a.stats_json, "write the summary as JSON to this file at exit");
  app.add_flag("--no-self-test", a.no_self_test, "skip the blob's self-test at start");
  app.add_flag("--force", a.force, "replace an existing --stats-json file");
  app.add_flag("--quiet,-q", a.quiet, "print only errors and warnings");
  return flipnet::tools::run_tool("flipnet-ecu", app, argc, argv, [&] { return run(a); });
}

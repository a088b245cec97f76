// flipnet-latency: how long a blob's Policy::step takes on this machine, step by step, with the
// statistics, histogram, misses and memory figures a real-time budget needs; with --can, the
// sensor-frame-to-actuator-frame latency of a running flipnet-ecu (docs/latency.md). Everything
// is checked and prepared before the measured loop, which reads the clock, steps and stores.
// Errors: "flipnet-latency: error: ..." and exit status 1.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>

#include "ports/linux/loaded_policy.h"
#include "ports/linux/realtime_setup.h"
#include "tools/common/file_io.h"
#include "tools/common/observation_csv_flags.h"
#include "tools/common/tool_error.h"
#include "tools/common/tool_main.h"
#include "tools/latency/can_probe.h"
#include "tools/latency/can_target.h"
#include "tools/latency/input_rows.h"
#include "tools/latency/latency_options.h"
#include "tools/latency/latency_report.h"
#include "tools/latency/latency_svg.h"
#include "tools/latency/report_csv.h"
#include "tools/latency/report_json.h"
#include "tools/latency/report_text.h"
#include "tools/latency/step_measurement.h"

namespace {

namespace latency = flipnet::tools::latency;
namespace lp = flipnet::linux_port;
using flipnet::tools::ToolError;

std::string status_text(const flipnet::Status& status) {
  char buffer[200];
  return flipnet::format_status(status, buffer, sizeof buffer);
}

void warn_if_touched(const latency::LatencyReport& r) {
  const char* what = r.has_can ? "exchanges" : "steps";
  if (r.faults.total() != 0)
    std::fprintf(stderr,
                 "flipnet-latency: warning: %lld page faults during the measured %s (memory "
                 "locked: %s)\n",
                 static_cast<long long>(r.faults.total()), what,
                 r.realtime.memory_locked ? "yes" : "no");
  if (r.heap.total() != 0)
    std::fprintf(stderr, "flipnet-latency: warning: %llu heap calls during the measured %s\n",
                 static_cast<unsigned long long>(r.heap.total()), what);
}

void write_outputs(const latency::LatencyReport& report) {
  const latency::LatencyArguments& a = report.plan.arguments;
  if (!a.json.empty())
    flipnet::tools::write_file_atomically(a.json, latency::report_json(report), a.force);
  if (!a.csv.empty())
    flipnet::tools::write_file_atomically(a.csv, latency::report_csv(report), a.force);
  if (!a.svg.empty())
    flipnet::tools::write_file_atomically(a.svg, latency::latency_svg(report), a.force);
}

int run(const latency::LatencyArguments& arguments) {
  latency::LatencyPlan plan = latency::plan_latency(arguments);
  const latency::LatencyArguments& a = plan.arguments;
  flipnet::tools::check_outputs_free({{"--json", a.json}, {"--csv", a.csv}, {"--svg", a.svg}},
                                     a.force);

  lp::LoadedPolicy loaded;
  char error[512];
  if (!loaded.load(a.model.c_str(), true, error, sizeof error)) throw ToolError(error);
  const flipnet::Model& model = loaded.model();

  latency::LatencyReport report;
  flipnet::can::IoBinding binding;
  uint32_t trigger = 0;
  if (plan.can_mode()) {
    binding = latency::load_binding(loaded, a.model);
    trigger = latency::resolve_trigger(a.trigger, binding);
    const uint32_t cycle_ms = binding.messages[trigger].cycle_time_ms;
    if (plan.period_ns == 0) plan.period_ns = int64_t{cycle_ms > 0 ? cycle_ms : 10} * 1000000;
    // The ECU steps its policy in WARMUP too, but answers with the safe action until the window
    // is full: measured exchanges start in RUN.
    if (!plan.warmup_given) plan.warmup = model.obs_len + 16;
  }
  const latency::InputRows rows =
      a.input.empty() ? latency::random_input_rows(model, plan.warmup + plan.steps, a.seed)
                      : latency::csv_input_rows(model, a.input, a.input_layout);
  // A reset is the ECU's own business on the bus: the probe cannot start an episode there.
  if (plan.can_mode() && !rows.reset_lines.empty())
    throw flipnet::tools::ToolError(
        "--input " + a.input + ":" + std::to_string(rows.reset_lines.front()) +
        ": '# reset' markers cannot be sent to the ECU with --can; remove them or split the "
        "file");
  std::unique_ptr<latency::CacheEvictor> evictor;
  if (a.cold_cache)
    evictor = std::make_unique<latency::CacheEvictor>(
        a.evict_bytes != 0 ? static_cast<size_t>(a.evict_bytes) : latency::default_evict_bytes());
  latency::Progress progress(!a.quiet, plan.can_mode() ? "exchanges" : "steps", plan.steps);

  report.plan = plan;
  report.mode = plan.can_mode() ? "can" : "step";
  report.model = latency::model_shape(model);
  report.arena_bytes = loaded.arena_size();
  report.blob_bytes = loaded.view().bytes().size;
  report.input_source = rows.source;
  report.input_rows = rows.count();
  report.warmup = plan.warmup;
  report.evict_bytes = evictor ? evictor->bytes() : 0;
  report.heap_method = lp::heap_call_counter_method();
  report.machine = latency::machine_info();
  report.build = latency::build_info();

  // Every buffer of the run exists now, so mlockall locks it and no page fault is left to come.
  std::unique_ptr<latency::MeasuredRun> steps;
  std::unique_ptr<latency::CanProbeRun> exchanges;
  if (plan.can_mode()) {
    exchanges = std::make_unique<latency::CanProbeRun>(plan.steps);
  } else {
    steps =
        std::make_unique<latency::MeasuredRun>(plan.steps, plan.period_ns > 0, model.action_dim);
  }
  lp::RealtimeRequest request;
  request.fifo_priority = static_cast<int>(a.rt_priority);
  request.cpu = static_cast<int>(a.cpu);
  report.realtime = lp::apply_realtime_setup(request);
  for (int i = 0; i < report.realtime.warning_count; ++i)
    std::fprintf(stderr, "flipnet-latency: warning: %s\n", report.realtime.warnings[i]);

  if (plan.can_mode()) {
    latency::CanProbeConfig config;
    config.interface = a.can;
    config.trigger = trigger;
    config.warmup = plan.warmup;
    config.steps = plan.steps;
    config.period_ns = plan.period_ns;
    config.peer_timeout_ns = plan.peer_timeout_ns;
    config.connect_timeout_ns = plan.connect_timeout_ns;
    config.evictor = evictor.get();
    config.progress = &progress;
    latency::run_can_probe(binding, rows, config, exchanges.get());
    report.has_can = true;
    report.can.run = exchanges.get();
    report.can.trigger = binding.message_name(trigger);
    const bool kernel = exchanges->own_frames_missing == 0;
    report.can.method = kernel ? "kernel-stamps" : "send-to-stamp";
    std::vector<int64_t> from_send;
    for (size_t k = 0; k < plan.steps; ++k) {
      if (exchanges->from_send_ns[k] < 0) continue;
      from_send.push_back(exchanges->from_send_ns[k]);
      report.samples.push_back(kernel ? exchanges->latency_ns[k] : exchanges->from_send_ns[k]);
    }
    report.can.from_send = latency::summarize(from_send);
    report.skipped_periods = exchanges->skipped_periods;
    report.faults = exchanges->faults;
    report.heap = exchanges->heap;
    report.peak_rss_kib = exchanges->after.peak_rss_kib;
    if (report.samples.empty())
      throw ToolError("--can " + a.can + ": none of the " + std::to_string(plan.steps) +
                      " measured exchanges was answered within --peer-timeout-ms");
  } else {
    latency::MeasureConfig config;
    config.warmup = plan.warmup;
    config.steps = plan.steps;
    config.period_ns = plan.period_ns;
    config.evictor = evictor.get();
    config.progress = &progress;
    latency::measure_steps(loaded.policy(), rows, config, steps.get());
    if (steps->failed) {
      const size_t row = steps->failed_step % rows.count();
      std::string where =
          "step " + std::to_string(steps->failed_step) + " (input row " + std::to_string(row) + ")";
      if (!rows.lines.empty()) where = a.input + ":" + std::to_string(rows.lines[row]);
      throw ToolError(where + ": " + status_text(steps->failure));
    }
    report.samples = steps->step_ns;
    if (plan.period_ns > 0) report.wake_ns = &steps->wake_ns;
    report.skipped_periods = steps->skipped_periods;
    report.faults = steps->faults;
    report.heap = steps->heap;
    report.peak_rss_kib = steps->after.peak_rss_kib;
    report.clock_overhead_ns = steps->clock_overhead_ns;
  }
  latency::summarize_samples(&report);
  if (!a.quiet) std::cout << latency::report_text(report) << std::flush;
  warn_if_touched(report);
  write_outputs(report);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "flipnet-latency: the step time of a FlipNet blob on this machine (min, quantiles, max, "
      "histogram, budget misses, page faults and heap calls), or with --can the sensor frame "
      "to actuator frame latency of a running flipnet-ecu"};
  app.footer("Every statistic, the JSON fields and the --can method: docs/latency.md.");
  latency::LatencyArguments a;
  app.add_option("model", a.model, "blob (.flip) to measure");
  app.add_option("--steps", a.steps,
                 "measured steps (with --can: exchanges), 1-20000000 (default 100000)");
  app.add_option("--warmup", a.warmup,
                 "steps run first and not measured (default 1000; with --can obs_len + 16 "
                 "exchanges)");
  app.add_option("--input", a.input,
                 "observation CSV to step on, cycled; '# reset' lines start an episode "
                 "(docs/replay.md; default: seeded random values within the model's input "
                 "scale)");
  flipnet::tools::ObservationCsvFlags csv_flags;
  flipnet::tools::add_observation_csv_flags(app, &csv_flags);
  app.add_option("--seed", a.seed, "seed of the random inputs (default 1)");
  app.add_option("--period-us", a.period_us,
                 "run each step at the next point of an absolute grid of this period, and report "
                 "wake latency (default: back to back; with --can: the trigger's cycle time)");
  app.add_option("--budget-us", a.budget_us, "count the steps longer than this (misses)");
  app.add_option("--bin-ns", a.bin_ns, "histogram bin width (default: from p99.9, about 100 bins)");
  app.add_flag("--cold-cache", a.cold_cache,
               "evict the caches before every step (outside the timing), as other tasks would");
  app.add_option("--evict-bytes", a.evict_bytes,
                 "with --cold-cache: bytes read to evict (default: twice the largest cache, 8-256 "
                 "MiB)");
  app.add_option("--rt-priority", a.rt_priority, "SCHED_FIFO priority 1-99 (a warning if denied)");
  app.add_option("--cpu", a.cpu, "pin to this CPU (a warning if denied)");
  app.add_option("--json", a.json, "write the report as JSON to this file");
  app.add_option("--csv", a.csv, "write one line per measured step to this file");
  app.add_option("--svg", a.svg, "draw the histogram and the time series to this SVG file");
  app.add_option("--can", a.can,
                 "measure sensor frame -> actuator frame against flipnet-ecu --trigger on this "
                 "interface");
  app.add_option("--trigger", a.trigger,
                 "with --can: the ECU's trigger message, sent last (default: the binding's last "
                 "received message)");
  app.add_option("--peer-timeout-ms", a.peer_timeout_ms,
                 "with --can: an exchange without an answer this long is lost (default 100)");
  app.add_option("--connect-timeout-ms", a.connect_timeout_ms,
                 "with --can: how long to wait for the ECU's first answer (default 10000)");
  app.add_flag("--force", a.force, "replace existing --json, --csv and --svg files");
  app.add_flag("--quiet,-q", a.quiet, "print only errors and warnings");
  return flipnet::tools::run_tool("flipnet-latency", app, argc, argv, [&] {
    a.input_layout = csv_flags.options();
    return run(a);
  });
}

#include "tools/latency/report_text.h"

#include <cstdarg>
#include <cstdio>

namespace flipnet::tools::latency {
namespace {

std::string format(const char* pattern, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* pattern, ...) {
  char text[1024];
  va_list args;
  va_start(args, pattern);
  std::vsnprintf(text, sizeof text, pattern, args);
  va_end(args);
  return text;
}

double us(int64_t ns) {
  return static_cast<double>(ns) * 1e-3;
}

std::string summary_line(const char* what, const SampleSummary& s) {
  return format(
      "%s (us): min %.3f  p50 %.3f  p90 %.3f  p99 %.3f  p99.9 %.3f  max %.3f (#%zu)  mean %.3f  "
      "stddev %.3f  (%zu samples)\n",
      what, us(s.min_ns), us(s.p50_ns), us(s.p90_ns), us(s.p99_ns), us(s.p999_ns), us(s.max_ns),
      s.max_index, s.mean_ns * 1e-3, s.stddev_ns * 1e-3, s.count);
}

std::string widths(const ModelShape& m) {
  std::string text;
  for (uint32_t w : m.layer_widths) text += (text.empty() ? "" : "-") + std::to_string(w);
  return text;
}

std::string realtime_line(const LatencyReport& r) {
  const linux_port::RealtimeResult& rt = r.realtime;
  std::string text =
      std::string("realtime: memory ") + (rt.memory_locked ? "locked" : "not locked");
  text += rt.fifo
              ? format(", SCHED_FIFO %lld", static_cast<long long>(r.plan.arguments.rt_priority))
              : ", SCHED_OTHER";
  text += rt.pinned ? format(", CPU %lld", static_cast<long long>(r.plan.arguments.cpu))
                    : ", not pinned";
  return text + format(" (%d warnings)\n", rt.warning_count);
}

std::string can_lines(const LatencyReport& r) {
  const CanProbeRun& run = *r.can.run;
  std::string text = format(
      "exchanges: %zu sent on %s, %llu answered, %llu lost (peer timeout %lld ms); connect took "
      "%zu, "
      "%llu unexpected actuator frames, %llu send failures\n",
      run.latency_ns.size(), r.plan.arguments.can.c_str(),
      static_cast<unsigned long long>(run.latency_ns.size() - run.lost),
      static_cast<unsigned long long>(run.lost),
      static_cast<long long>(r.plan.peer_timeout_ns / 1000000), run.connect_attempts,
      static_cast<unsigned long long>(run.unexpected_frames),
      static_cast<unsigned long long>(run.send_failures));
  text += format("method: %s (%llu own frames not seen, %llu frames without a kernel stamp)\n",
                 r.can.method.c_str(), static_cast<unsigned long long>(run.own_frames_missing),
                 static_cast<unsigned long long>(run.missing_kernel_stamps));
  return text + summary_line("from send()", r.can.from_send);
}

}  // namespace

std::string report_text(const LatencyReport& r) {
  const bool can = r.has_can;
  std::string text = format(
      "flipnet-latency: %s (%s, obs %u x %u, action %u, layers %s), arena %zu bytes, blob %zu "
      "bytes\n",
      r.plan.arguments.model.c_str(), r.model.architecture.c_str(), r.model.obs_dim,
      r.model.obs_len, r.model.action_dim, widths(r.model).c_str(), r.arena_bytes, r.blob_bytes);
  text += format(
      "input: %s, %zu rows; %zu %s after %zu warm-up, %s%s\n", r.input_source.c_str(), r.input_rows,
      r.summary.count, can ? "answered exchanges" : "steps", r.warmup,
      r.plan.period_ns > 0
          ? format("every %lld us", static_cast<long long>(r.plan.period_ns / 1000)).c_str()
          : "back to back",
      r.evict_bytes > 0 ? format(", caches evicted (%zu MiB)", r.evict_bytes >> 20).c_str() : "");
  if (can) {
    text += format("trigger %s: sensor frame arrival -> actuator frame departure\n",
                   r.can.trigger.c_str());
  }
  text += summary_line(can ? "latency" : "step time", r.summary);
  if (can) text += can_lines(r);
  if (r.wake_ns != nullptr) {
    text += summary_line("wake latency", r.wake);
    text += format("skipped periods: %llu\n", static_cast<unsigned long long>(r.skipped_periods));
  }
  if (r.plan.budget_ns > 0) {
    text += format("budget %.3f us: %llu misses", us(r.plan.budget_ns),
                   static_cast<unsigned long long>(r.misses.count));
    text += r.misses.first_index >= 0
                ? format(", the first at #%lld\n", static_cast<long long>(r.misses.first_index))
                : "\n";
  }
  text += format(
      "memory: peak RSS %lld KiB; during the measured %s: %lld page faults (%lld minor, %lld "
      "major), %llu heap calls (%llu allocations, %llu frees; %s)\n",
      static_cast<long long>(r.peak_rss_kib), can ? "exchanges" : "steps",
      static_cast<long long>(r.faults.total()), static_cast<long long>(r.faults.minor),
      static_cast<long long>(r.faults.major), static_cast<unsigned long long>(r.heap.total()),
      static_cast<unsigned long long>(r.heap.allocations),
      static_cast<unsigned long long>(r.heap.frees), r.heap_method.c_str());
  if (!can)
    text += format("clock: a pair of clock reads costs %lld ns, inside every step time\n",
                   static_cast<long long>(r.clock_overhead_ns));
  text += realtime_line(r);
  text += format("machine: %s (%d CPUs), %s; %s %s build (%s), %s kernels; %s\n",
                 r.machine.cpu.c_str(), r.machine.online_cpus, r.machine.kernel.c_str(),
                 r.build.target.c_str(), r.build.build_type.c_str(), r.build.compiler.c_str(),
                 r.model.kernels.c_str(), r.machine.date.c_str());
  text += format("# histogram of %s: bin %.3f us; lower edge [us] count (empty bins left out)\n",
                 can ? "latency" : "step time", us(r.histogram.bin_width_ns()));
  return text + histogram_text(r.histogram);
}

}  // namespace flipnet::tools::latency

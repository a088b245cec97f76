#include "tools/latency/report_json.h"

#include <nlohmann/json.hpp>

namespace flipnet::tools::latency {
namespace {

using nlohmann::ordered_json;

double us(int64_t ns) {
  return static_cast<double>(ns) * 1e-3;
}

// The statistics of one series, with the names the top level uses for the main one.
void put_summary(ordered_json& j, const SampleSummary& s) {
  j["count"] = s.count;
  j["min_us"] = us(s.min_ns);
  j["p50_us"] = us(s.p50_ns);
  j["p90_us"] = us(s.p90_ns);
  j["p99_us"] = us(s.p99_ns);
  j["p999_us"] = us(s.p999_ns);
  j["max_us"] = us(s.max_ns);
  j["max_index"] = s.max_index;
  j["mean_us"] = s.mean_ns * 1e-3;
  j["stddev_us"] = s.stddev_ns * 1e-3;
}

ordered_json histogram_json(const control::LatencyHistogram& h) {
  ordered_json bins = ordered_json::array();
  const uint32_t in_use = bins_in_use(h);
  for (uint32_t i = 0; i < in_use; ++i) {
    if (h.bin(i) != 0) bins.push_back({us(static_cast<int64_t>(i) * h.bin_width_ns()), h.bin(i)});
  }
  return {{"bin_us", us(h.bin_width_ns())},
          {"bin_count", in_use},
          {"bins", bins},
          {"overflow", h.overflow()}};
}

ordered_json can_json(const LatencyReport& r) {
  const CanProbeRun& run = *r.can.run;
  ordered_json j;
  j["interface"] = r.plan.arguments.can;
  j["trigger"] = r.can.trigger;
  j["method"] = r.can.method;
  j["exchanges"] = run.latency_ns.size();
  j["answered"] = run.latency_ns.size() - run.lost;
  j["lost"] = run.lost;
  j["connect_attempts"] = run.connect_attempts;
  j["warmup_lost"] = run.warmup_lost;
  j["unexpected_frames"] = run.unexpected_frames;
  j["own_frames_missing"] = run.own_frames_missing;
  j["missing_kernel_stamps"] = run.missing_kernel_stamps;
  j["send_failures"] = run.send_failures;
  j["frames_sent"] = run.frames_sent;
  j["answered_total"] = run.answered_total;
  j["values_moved_into_range"] = run.values_moved_into_range;
  j["peer_timeout_ms"] = r.plan.peer_timeout_ns / 1000000;
  ordered_json from_send;
  put_summary(from_send, r.can.from_send);
  j["from_send"] = from_send;
  return j;
}

}  // namespace

std::string report_json(const LatencyReport& r) {
  const LatencyArguments& a = r.plan.arguments;
  ordered_json j;
  j["tool"] = "flipnet-latency";
  j["mode"] = r.mode;
  j["model_path"] = a.model;
  j["model"] = {{"architecture", r.model.architecture}, {"filter", r.model.filter},
                {"obs_dim", r.model.obs_dim},           {"obs_len", r.model.obs_len},
                {"action_dim", r.model.action_dim},     {"layer_widths", r.model.layer_widths}};
  j["arena_bytes"] = r.arena_bytes;
  j["blob_bytes"] = r.blob_bytes;
  j["input"] = {{"source", r.input_source}, {"rows", r.input_rows}};
  j["steps"] = r.summary.count;
  j["warmup"] = r.warmup;
  j["period_us"] = r.plan.period_ns > 0 ? ordered_json(us(r.plan.period_ns)) : ordered_json();
  j["budget_us"] = r.plan.budget_ns > 0 ? ordered_json(us(r.plan.budget_ns)) : ordered_json();
  j["cold_cache"] = r.evict_bytes > 0;
  j["evict_bytes"] = r.evict_bytes;
  ordered_json stats;
  put_summary(stats, r.summary);
  for (auto& item : stats.items()) {
    if (item.key() != "count") j[item.key()] = item.value();
  }
  j["quantiles"] = "nearest rank: the sorted samples' element ceil(q * n) - 1";
  j["misses"] = r.misses.count;
  j["first_miss_index"] =
      r.misses.first_index >= 0 ? ordered_json(r.misses.first_index) : ordered_json();
  if (r.wake_ns != nullptr) {
    ordered_json wake;
    put_summary(wake, r.wake);
    j["wake_latency"] = wake;
  } else {
    j["wake_latency"] = nullptr;
  }
  j["skipped_periods"] = r.skipped_periods;
  j["page_faults"] = r.faults.total();
  j["minor_faults"] = r.faults.minor;
  j["major_faults"] = r.faults.major;
  j["heap_calls"] = r.heap.total();
  j["heap_allocations"] = r.heap.allocations;
  j["heap_frees"] = r.heap.frees;
  j["heap_counter"] = r.heap_method;
  j["peak_rss_kib"] = r.peak_rss_kib;
  j["clock_overhead_ns"] = r.clock_overhead_ns;
  j["histogram"] = histogram_json(r.histogram);
  ordered_json warnings = ordered_json::array();
  for (int i = 0; i < r.realtime.warning_count; ++i) warnings.push_back(r.realtime.warnings[i]);
  j["realtime"] = {{"memory_locked", r.realtime.memory_locked},
                   {"fifo", r.realtime.fifo},
                   {"priority", a.rt_priority},
                   {"pinned", r.realtime.pinned},
                   {"cpu", a.cpu},
                   {"warnings", warnings}};
  j["build"] = {{"compiler", r.build.compiler},
                {"build_type", r.build.build_type},
                {"flags", r.build.flags},
                {"target", r.build.target},
                {"kernels", r.model.kernels}};
  j["machine"] = {{"cpu", r.machine.cpu},
                  {"online_cpus", r.machine.online_cpus},
                  {"kernel", r.machine.kernel},
                  {"governor", r.machine.governor}};
  j["date"] = r.machine.date;
  if (r.has_can) j["can"] = can_json(r);
  return j.dump(2) + "\n";
}

}  // namespace flipnet::tools::latency

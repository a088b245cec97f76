#include <nlohmann/json.hpp>

#include "tools/ecu/ecu_summary.h"
#include "tools/ecu/event_reporter.h"

namespace flipnet::tools::ecu {
namespace {

using nlohmann::ordered_json;

double us(int64_t ns) {
  return static_cast<double>(ns) * 1e-3;
}

ordered_json latency(const control::LatencyHistogram& h) {
  ordered_json j;
  j["count"] = h.count();
  j["min_us"] = us(h.min_ns());
  j["p50_us"] = us(h.quantile_ns(0.5));
  j["p99_us"] = us(h.quantile_ns(0.99));
  j["p999_us"] = us(h.quantile_ns(0.999));
  j["max_us"] = us(h.max_ns());
  j["max_cycle"] = h.max_cycle();
  j["mean_us"] = h.mean_ns() * 1e-3;
  j["stddev_us"] = h.stddev_ns() * 1e-3;
  j["bin_us"] = us(h.bin_width_ns());
  j["overflow"] = h.overflow();
  return j;
}

ordered_json fault_list(uint32_t faults) {
  ordered_json list = ordered_json::array();
  for (uint32_t b = 0; b < control::kFaultBitCount; ++b) {
    if ((faults & (1u << b)) != 0) list.push_back(control::fault_bit_name(1u << b));
  }
  return list;
}

}  // namespace

std::string summary_json(const EcuRun& run) {
  const control::LoopStatistics& s = run.loop.statistics();
  const EcuArguments& a = run.plan.arguments;
  ordered_json j;
  j["model"] = a.model;
  j["interface"] = a.can;
  j["mode"] = a.trigger.empty() ? "periodic" : "triggered";
  if (!a.trigger.empty()) j["trigger"] = a.trigger;
  j["period_us"] = a.period_us;
  j["deadline_us"] = us(run.loop.config().deadline_ns);
  j["safe_action"] = a.safe_action;
  j["duration_s"] = static_cast<double>(run.driver.end_ns - run.driver.start_ns) * 1e-9;
  j["stopped_by"] = run.driver.error != 0          ? "error"
                    : run.driver.stopped_by_signal ? "signal"
                                                   : "duration";
  if (run.driver.error != 0)
    j["error"] =
        std::string(run.driver.failed_call) + ": " + linux_port::errno_text(run.driver.error);
  j["final_state"] = control::ecu_state_name(run.loop.state());
  j["cycles"] = s.cycles;
  j["policy_cycles"] = s.policy_cycles;
  j["safe_cycles"] = s.safe_cycles;
  j["deadline_misses"] = s.deadline_misses;
  j["skipped_periods"] = s.skipped_periods;
  j["timeout_cycles"] = s.timeout_cycles;
  j["stale_cycles"] = s.stale_cycles;
  j["invalid_input_cycles"] = s.invalid_input_cycles;
  j["e2e_fault_cycles"] = s.e2e_fault_cycles;
  j["non_finite_outputs"] = s.non_finite_outputs;
  j["bus_off_cycles"] = s.bus_off_cycles;
  j["link_down_cycles"] = s.link_down_cycles;
  j["policy_resets"] = s.policy_resets;
  j["clamped_actions"] = s.clamped_actions;
  ordered_json states, cycles;
  for (uint32_t i = 0; i < control::kEcuStateCount; ++i) {
    const char* name = control::ecu_state_name(static_cast<control::EcuState>(i));
    states[name] = static_cast<double>(s.time_in_state_ns[i]) * 1e-9;
    cycles[name] = s.cycles_in_state[i];
  }
  j["time_in_state_s"] = states;
  j["cycles_in_state"] = cycles;
  j["transition_count"] = s.transition_count;
  ordered_json transitions = ordered_json::array();
  const uint64_t kept = s.transition_count < control::LoopStatistics::kKeptTransitions
                            ? s.transition_count
                            : control::LoopStatistics::kKeptTransitions;
  for (uint64_t i = 0; i < kept; ++i) {
    const control::StateTransition& t = s.transitions[i];
    transitions.push_back({{"cycle", t.cycle},
                           {"time_s", static_cast<double>(t.time_ns - run.driver.start_ns) * 1e-9},
                           {"from", control::ecu_state_name(t.from)},
                           {"to", control::ecu_state_name(t.to)},
                           {"faults", fault_list(t.faults)}});
  }
  j["transitions"] = transitions;
  j["compute"] = latency(s.compute_time);
  j["wake_latency"] = latency(s.wake_latency);
  j["cycle"] = latency(s.cycle_time);
  j["input_age"] = latency(s.input_age);
  const linux_port::CanSocketCounters& c = run.socket.counters();
  j["frames"] = {{"received", s.frames_received},      {"accepted", s.frames_accepted},
                 {"not_bound", s.frames_not_bound},    {"wrong_format", s.frames_wrong_format},
                 {"e2e_rejected", s.e2e_rejections},   {"sent", s.frames_sent},
                 {"dropped", s.frames_dropped},        {"kernel_rx_drops", c.rx_kernel_drops},
                 {"error_frames", c.rx_error_frames},  {"link_down_events", c.link_down_events},
                 {"link_up_events", c.link_up_events}, {"reattachments", c.reattachments}};
  const linux_port::CanBusCounters& b = run.socket.bus_state().counters();
  j["bus"] = {{"state", linux_port::can_bus_state_name(run.socket.bus_state().state())},
              {"bus_off_entries", b.bus_off_entries},
              {"passive_entries", b.passive_entries},
              {"restarts", b.restarts}};
  ordered_json warnings = ordered_json::array();
  for (int i = 0; i < run.realtime.warning_count; ++i) warnings.push_back(run.realtime.warnings[i]);
  j["realtime"] = {{"memory_locked", run.realtime.memory_locked},
                   {"fifo", run.realtime.fifo},
                   {"priority", a.rt_priority},
                   {"pinned", run.realtime.pinned},
                   {"cpu", a.cpu},
                   {"page_faults_after_warmup", run.driver.page_faults_after_warmup},
                   {"warnings", warnings}};
  j["events_dropped"] = run.events_dropped;
  return j.dump(2) + "\n";
}

}  // namespace flipnet::tools::ecu

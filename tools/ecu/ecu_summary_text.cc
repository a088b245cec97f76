#include <cstdarg>
#include <cstdio>
#include <string>

#include "tools/ecu/ecu_summary.h"

namespace flipnet::tools::ecu {
namespace {

std::string line(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string line(const char* format, ...) {
  char buffer[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

std::string latency_row(const char* name, const control::LatencyHistogram& h) {
  return line("  %-13s p50 %8.1f  p99 %8.1f  p99.9 %8.1f  max %8.1f us (cycle %llu)\n", name,
              static_cast<double>(h.quantile_ns(0.5)) * 1e-3,
              static_cast<double>(h.quantile_ns(0.99)) * 1e-3,
              static_cast<double>(h.quantile_ns(0.999)) * 1e-3,
              static_cast<double>(h.max_ns()) * 1e-3,
              static_cast<unsigned long long>(h.max_cycle()));
}

}  // namespace

std::string summary_text(const EcuRun& run) {
  const control::LoopStatistics& s = run.loop.statistics();
  using ull = unsigned long long;
  std::string text;
  text += line("flipnet-ecu summary: %llu cycles in %.3f s, final state %s\n", ull(s.cycles),
               static_cast<double>(run.driver.end_ns - run.driver.start_ns) * 1e-9,
               control::ecu_state_name(run.loop.state()));
  text += line(
      "  policy action %llu, safe action %llu, deadline misses %llu, skipped periods %llu"
      ", timeouts %llu\n",
      ull(s.policy_cycles), ull(s.safe_cycles), ull(s.deadline_misses), ull(s.skipped_periods),
      ull(s.timeout_cycles));
  text += "  time in state:";
  for (uint32_t i = 0; i < control::kEcuStateCount; ++i)
    text += line(" %s %.3f s (%llu)", control::ecu_state_name(static_cast<control::EcuState>(i)),
                 static_cast<double>(s.time_in_state_ns[i]) * 1e-9, ull(s.cycles_in_state[i]));
  text += "\n  state history:";
  const uint64_t kept = s.transition_count < control::LoopStatistics::kKeptTransitions
                            ? s.transition_count
                            : control::LoopStatistics::kKeptTransitions;
  if (kept == 0) text += " none";
  for (uint64_t i = 0; i < kept; ++i) {
    const control::StateTransition& t = s.transitions[i];
    text += line("%s %s@%llu", i == 0 ? "" : ",", control::ecu_state_name(t.to), ull(t.cycle));
  }
  if (s.transition_count > kept) text += line(" (+%llu more)", ull(s.transition_count - kept));
  text += "\n";
  text += line(
      "  faults: stale %llu, invalid %llu, E2E %llu, bus-off %llu, link down %llu, "
      "non-finite output %llu cycles\n",
      ull(s.stale_cycles), ull(s.invalid_input_cycles), ull(s.e2e_fault_cycles),
      ull(s.bus_off_cycles), ull(s.link_down_cycles), ull(s.non_finite_outputs));
  text += latency_row("compute", s.compute_time);
  text += latency_row("wake latency", s.wake_latency);
  text += latency_row("cycle", s.cycle_time);
  text += latency_row("input age", s.input_age);
  text += line(
      "  frames: in %llu (accepted %llu, E2E rejected %llu, other %llu), out %llu, "
      "dropped %llu, kernel RX drops %u\n",
      ull(s.frames_received), ull(s.frames_accepted), ull(s.e2e_rejections),
      ull(s.frames_not_bound + s.frames_wrong_format), ull(s.frames_sent), ull(s.frames_dropped),
      run.socket.counters().rx_kernel_drops);
  if (run.driver.page_faults_after_warmup >= 0)
    text += line("  page faults after warm-up: %ld\n", run.driver.page_faults_after_warmup);
  return text;
}

}  // namespace flipnet::tools::ecu

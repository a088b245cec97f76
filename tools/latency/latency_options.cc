#include "tools/latency/latency_options.h"

#include <cmath>

#include "tools/common/number_text.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools::latency {
namespace {

void needs_can(bool given, const LatencyArguments& a, const char* flag) {
  if (given && a.can.empty()) throw ToolError(std::string(flag) + " needs --can IFACE");
}

}  // namespace

LatencyPlan plan_latency(const LatencyArguments& a) {
  LatencyPlan plan;
  plan.arguments = a;
  if (a.model.empty()) throw ToolError("MODEL.flip is required (see --help)");
  check_range(a.steps, 1, kMaxSteps, "--steps", "");
  plan.steps = static_cast<size_t>(a.steps);
  plan.warmup_given = a.warmup != -1;
  if (plan.warmup_given) check_range(a.warmup, 0, 10000000, "--warmup", "");
  plan.warmup = plan.warmup_given ? static_cast<size_t>(a.warmup) : 1000;
  if (a.period_us != 0) check_range(a.period_us, 10, 10000000, "--period-us", " us");
  plan.period_ns = a.period_us * 1000;
  if (a.budget_us != 0.0 && !(a.budget_us > 0.0 && a.budget_us <= 1e7))
    throw ToolError("--budget-us: must be above 0 and at most 1e7 us");
  plan.budget_ns = static_cast<int64_t>(std::llround(a.budget_us * 1000.0));
  if (a.budget_us != 0.0 && plan.budget_ns < 1)
    throw ToolError("--budget-us: below the 1 ns resolution");
  if (a.bin_ns != 0) check_range(a.bin_ns, 1, 1000000000, "--bin-ns", " ns");
  plan.bin_ns = a.bin_ns;
  if (a.rt_priority != 0) check_range(a.rt_priority, 1, 99, "--rt-priority", " (SCHED_FIFO)");
  if (a.cpu != -1) check_range(a.cpu, 0, 1023, "--cpu", "");
  if (a.evict_bytes != 0) {
    if (!a.cold_cache) throw ToolError("--evict-bytes needs --cold-cache");
    check_range(a.evict_bytes, 4096, int64_t{1} << 34, "--evict-bytes", " bytes");
  }
  needs_can(a.peer_timeout_ms != 0, a, "--peer-timeout-ms");
  needs_can(a.connect_timeout_ms != 0, a, "--connect-timeout-ms");
  needs_can(!a.trigger.empty(), a, "--trigger");
  if (a.peer_timeout_ms != 0) check_range(a.peer_timeout_ms, 1, 60000, "--peer-timeout-ms", " ms");
  if (a.connect_timeout_ms != 0)
    check_range(a.connect_timeout_ms, 1, 600000, "--connect-timeout-ms", " ms");
  if (plan.can_mode() && a.period_us != 0 && a.period_us < 100)
    throw ToolError("--period-us " + std::to_string(a.period_us) +
                    ": with --can must be 100 to 10000000 us");
  plan.peer_timeout_ns = (a.peer_timeout_ms != 0 ? a.peer_timeout_ms : 100) * 1000000;
  plan.connect_timeout_ns = (a.connect_timeout_ms != 0 ? a.connect_timeout_ms : 10000) * 1000000;
  return plan;
}

}  // namespace flipnet::tools::latency

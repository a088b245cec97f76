// flipnet-latency's command line, checked: every value is range-checked here with a message
// naming the flag before any work starts; what needs the model (--trigger against the binding)
// is checked once the blob is loaded. Throws ToolError.
#pragma once

#include <cstdint>
#include <string>

#include "tools/common/observation_csv.h"

namespace flipnet::tools::latency {

// As the user typed them (CLI11 fills this). Sentinels (0, -1, "") mean "not given".
struct LatencyArguments {
  std::string model, input, json, csv, svg, can, trigger;
  int64_t steps = 100000;
  int64_t warmup = -1;     // -1: 1000 steps, or obs_len + 16 exchanges with --can
  int64_t period_us = 0;   // 0: back to back (with --can: the trigger message's cycle time)
  double budget_us = 0.0;  // 0: no budget
  int64_t bin_ns = 0;      // 0: chosen from p99.9
  int64_t rt_priority = 0, cpu = -1;
  int64_t evict_bytes = 0;  // 0: from the cache sizes
  int64_t peer_timeout_ms = 0, connect_timeout_ms = 0;
  uint64_t seed = 1;
  bool cold_cache = false, force = false, quiet = false;
  ObservationCsvOptions input_layout;  // --header, --no-header, --index-column
};

struct LatencyPlan {
  LatencyArguments arguments;
  size_t steps = 0;
  size_t warmup = 0;  // with --can and no --warmup: fixed up by the probe from obs_len
  bool warmup_given = false;
  int64_t period_ns = 0;
  int64_t budget_ns = 0;  // 0: none
  int64_t bin_ns = 0;
  int64_t peer_timeout_ns = 0;
  int64_t connect_timeout_ns = 0;
  bool can_mode() const { return !arguments.can.empty(); }
};

constexpr int64_t kMaxSteps = 20000000;  // 160 MB of samples and as much for the sorted copy

LatencyPlan plan_latency(const LatencyArguments& arguments);

}  // namespace flipnet::tools::latency

// Everything a run found, in one place for the text summary, the JSON, the CSV and the SVG: the
// model and machine, the statistics and histogram of the main series (step times, or with --can
// the frame-to-frame latency), misses against the budget, memory, faults and heap calls.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ports/linux/heap_call_counter.h"
#include "ports/linux/realtime_setup.h"
#include "runtime/model.h"
#include "tools/latency/can_probe.h"
#include "tools/latency/histogram.h"
#include "tools/latency/latency_options.h"
#include "tools/latency/machine_info.h"
#include "tools/latency/resource_usage.h"
#include "tools/latency/statistics.h"

namespace flipnet::tools::latency {

struct ModelShape {
  std::string architecture;  // "flipnet", "mlp", "lipsnet"
  std::string filter;        // "spectral-2d", "temporal-fir", "none"
  uint32_t obs_dim = 0, obs_len = 0, action_dim = 0;
  std::vector<uint32_t> layer_widths;  // the policy layers' outputs, in order
  std::string kernels;  // the kernel set prepare_model picked for this CPU ("avx2-fma", ...)
};

ModelShape model_shape(const Model& model);

struct Misses {
  uint64_t count = 0;
  int64_t first_index = -1;  // -1: none
};

// Samples strictly above `budget_ns`; none when budget_ns is 0.
Misses count_misses(const std::vector<int64_t>& samples, int64_t budget_ns);

struct CanReport {
  const CanProbeRun* run = nullptr;
  std::string trigger;      // the trigger message's name
  std::string method;       // "kernel-stamps" or "send-to-stamp"
  SampleSummary from_send;  // the clock read before send() -> the last actuator frame's stamp
};

struct LatencyReport {
  LatencyPlan plan;
  std::string mode;  // "step" or "can"
  ModelShape model;
  size_t arena_bytes = 0, blob_bytes = 0;
  std::string input_source;
  size_t input_rows = 0;
  size_t warmup = 0;  // as run

  // The main series, in run order (step mode: every step's ns; --can: the answered exchanges).
  std::vector<int64_t> samples;
  SampleSummary summary;
  control::LatencyHistogram histogram;
  Misses misses;
  const std::vector<int64_t>* wake_ns = nullptr;  // step mode with a period
  SampleSummary wake;
  uint64_t skipped_periods = 0;

  FaultCount faults;
  linux_port::HeapCallCount heap;
  std::string heap_method;
  int64_t peak_rss_kib = 0;
  int64_t clock_overhead_ns = 0;
  size_t evict_bytes = 0;  // 0: no --cold-cache
  linux_port::RealtimeResult realtime;

  MachineInfo machine;
  BuildInfo build;
  bool has_can = false;
  CanReport can;
};

// Statistics, histogram and misses of report->samples (bin from the plan or from p99.9).
void summarize_samples(LatencyReport* report);

}  // namespace flipnet::tools::latency

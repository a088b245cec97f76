#include "tools/latency/latency_report.h"

namespace flipnet::tools::latency {

ModelShape model_shape(const Model& model) {
  ModelShape shape;
  switch (model.architecture) {
    case blob::Architecture::kFlipNet:
      shape.architecture = "flipnet";
      break;
    case blob::Architecture::kMlp:
      shape.architecture = "mlp";
      break;
    case blob::Architecture::kLipsNet:
      shape.architecture = "lipsnet";
      break;
  }
  switch (model.filter) {
    case blob::FilterKind::kNone:
      shape.filter = "none";
      break;
    case blob::FilterKind::kSpectral2d:
      shape.filter = "spectral-2d";
      break;
    case blob::FilterKind::kTemporalFir:
      shape.filter = "temporal-fir";
      break;
  }
  shape.obs_dim = model.obs_dim;
  shape.obs_len = model.obs_len;
  shape.action_dim = model.action_dim;
  for (uint32_t i = 0; i < model.policy_layer_count; ++i)
    shape.layer_widths.push_back(model.policy_layers[i].outputs);
  const kernels::KernelSet* set =
      model.policy_layer_count > 0 ? model.policy_layers[0].kernels : nullptr;
  shape.kernels = set != nullptr && set->name != nullptr ? set->name : "unknown";
  return shape;
}

Misses count_misses(const std::vector<int64_t>& samples, int64_t budget_ns) {
  Misses misses;
  if (budget_ns <= 0) return misses;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (samples[i] <= budget_ns) continue;
    if (misses.count == 0) misses.first_index = static_cast<int64_t>(i);
    ++misses.count;
  }
  return misses;
}

void summarize_samples(LatencyReport* report) {
  report->summary = summarize(report->samples);
  const int64_t bin = report->plan.bin_ns != 0
                          ? report->plan.bin_ns
                          : auto_bin_ns(report->summary.p50_ns, report->summary.p999_ns);
  record_samples(report->samples, bin, &report->histogram);
  report->misses = count_misses(report->samples, report->plan.budget_ns);
  if (report->wake_ns != nullptr) report->wake = summarize(*report->wake_ns);
}

}  // namespace flipnet::tools::latency

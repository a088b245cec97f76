// The models the benchmarks run: FlipNet and LipsNet specs with random weights, exported in
// memory through the exporter's own planner and writer (no files), and the committed
// models/benchmark blobs with the PyTorch actions recorded for them.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ports/linux/loaded_policy.h"
#include "tools/common/aligned_bytes.h"
#include "tools/export/model_spec.h"

namespace flipnet::microbench {

struct FlipNetShape {
  uint32_t obs_dim = 0;
  uint32_t obs_len = 0;
  std::vector<uint32_t> hidden;
  uint32_t action_dim = 0;
  blob::FilterKind filter = blob::FilterKind::kSpectral2d;
};

// FlipNet as tools/train/make_benchmark_models.py makes it: PyTorch's default Linear init
// (uniform +-1/sqrt(inputs)) from `seed`, GELU hidden, tanh output, a kernel near 1, the window
// newest-first and padded with the first row.
tools::ModelSpec flipnet_spec(const FlipNetShape& shape, uint32_t seed);

// LipsNet f (GELU hidden, identity output) with a global K or GOPS's local K network (tanh
// hidden 64, 64, softplus output), eps 1e-4, tanh output map.
tools::ModelSpec lipsnet_spec(uint32_t obs_dim, const std::vector<uint32_t>& hidden,
                              uint32_t action_dim, blob::LipschitzK k, uint32_t seed);

// A plain MLP of one layer, inputs -> outputs, with the identity activation: a dense layer as
// prepare_model sets it up (with the kernels it picks for this CPU).
tools::ModelSpec single_layer_spec(uint32_t inputs, uint32_t outputs, uint32_t seed);

// A spec written to blob bytes, opened, prepared and bound to a Policy over its own arena.
struct BuiltModel {
  tools::ModelSpec spec;
  std::unique_ptr<tools::AlignedBytes> blob;
  linux_port::LoadedPolicy opened;
  std::string error;  // empty when it opened and its self-test (the double reference) passed
};

// Built on first use and kept for the run: Google Benchmark calls a benchmark function several
// times, and building (the self-test's double reference) costs more than the measurement.
BuiltModel& built_model(const std::string& key, const std::function<tools::ModelSpec()>& make);

// A committed models/benchmark/<name>.flip loaded as the product tools load it, replayed once
// from reset on its recorded observations against PyTorch's float64 actions.
struct RecordedModel {
  linux_port::LoadedPolicy loaded;
  std::vector<float> observations;  // steps x obs_dim
  uint32_t steps = 0;
  double worst_error = 0.0;  // against the recorded actions, relative to max(1, |expected|)
  std::string error;         // empty when it loaded, passed its self-test and matched
};
RecordedModel& recorded_model(const std::string& name);

// Normal(0, 1) rows, the same for a given seed.
std::vector<float> random_rows(uint32_t rows, uint32_t cols, uint32_t seed);

}  // namespace flipnet::microbench

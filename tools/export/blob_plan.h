// ModelSpec + self-test -> the records and float32 tensors of a blob, before layout. This is
// where the derived forms are computed: G or the 1-D taps from K (spectral_kernel.h), the
// BatchNorm fold (batch_norm_fold.h), softplus(k) for a global LipsNet K. Every float32 value is
// checked finite, naming the tensor. Tensor order and metadata text are fixed, so equal inputs
// give equal plans.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "runtime/blob_format.h"
#include "tools/export/io_plan.h"
#include "tools/export/model_spec.h"
#include "tools/export/self_test.h"

namespace flipnet::tools {

struct PlannedTensor {
  blob::TensorRole role = blob::TensorRole::kLayerWeight;
  blob::Network network = blob::Network::kPolicy;
  uint32_t index = 0;
  uint32_t rows = 0;
  uint32_t cols = 0;
  blob::DataType dtype = blob::DataType::kFloat32;
  std::vector<float> values;  // rows*cols floats, or rows*cols (re, im) pairs
  std::string name;           // for messages, e.g. "policy layer 2 weight (policy.pi.4)"
};

struct BlobPlan {
  blob::ModelRecord model{};
  std::vector<blob::LayerRecord> layers;
  std::vector<PlannedTensor> tensors;
  std::string metadata;      // "key=value\n" lines
  std::optional<IoPlan> io;  // the CAN binding (kIo section), with --dbc
};

BlobPlan plan_blob(const ModelSpec& spec, const SelfTestVector& self_test);

// The metadata lines: exporter_version, source_path, source_format, source_sha256,
// source_architecture, source_layout, source_prefix, [source_iteration_file], [source_entry],
// [source_stochastic_head], created_by_flags.
std::string blob_metadata(const ModelSpec& spec);

const char* source_architecture_name(blob::SourceArchitecture arch);
const char* architecture_name(blob::Architecture arch);

}  // namespace flipnet::tools

// The library entry point: checkpoint (or GOPS run) + flags -> a validated blob.
//   read_checkpoint -> build_model_spec -> make_self_test -> plan_blob [+ plan_can_binding with
//   --dbc] -> serialize_blob -> the runtime opens, prepares and self-tests the bytes
//   (runtime_check.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tools/export/checkpoint/checkpoint_reader.h"
#include "tools/export/export_options.h"
#include "tools/export/model_spec.h"

namespace flipnet::tools {

struct ExportResult {
  std::vector<uint8_t> blob;
  ModelSpec spec;
  std::vector<std::string> warnings;
  std::vector<std::string> notes;    // choices made for the user (file, state dict, head), printed
  float runtime_worst_error = 0.0f;  // the runtime's self-test error on the blob
};

// From a checkpoint already read (the tests build CheckpointSource in memory).
ExportResult export_from_source(const CheckpointSource& source, const ExportOptions& options);

// Reads options.input (file or GOPS run directory, options.iteration_file) and exports it.
ExportResult export_blob(const ExportOptions& options);

// One line for people: "flipnet (source flipnet, prefix ''), obs_dim 10, ...".
std::string describe_export(const ExportResult& result);

}  // namespace flipnet::tools

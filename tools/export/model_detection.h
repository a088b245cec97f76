// Checkpoint + flags (+ GOPS config.json) -> ModelSpec: finds the layout and prefix
// (key_layout.h), reads the layers, filter and K network, and settles every setting from, in
// order, the flag (a warning when it overrides config.json), the checkpoint or config.json, and
// the public code's default; docs/exporter.md lists where each default comes from.
#pragma once

#include <string>
#include <vector>

#include "tools/export/checkpoint/checkpoint_reader.h"
#include "tools/export/export_options.h"
#include "tools/export/model_spec.h"

namespace flipnet::tools {

// Throws ToolError on anything inconsistent or that the runtime cannot run; appends
// human-readable warnings (flag overrides, ignored keys) to `warnings` if not null.
ModelSpec build_model_spec(const CheckpointSource& source, const ExportOptions& options,
                           std::vector<std::string>* warnings);

}  // namespace flipnet::tools

// The exporter's one entry point for weights: a checkpoint file or GOPS run folder in, named dense
// tensors (plus the GOPS config, if any) and the SHA-256 of the file read out.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tools/export/checkpoint/gops_run.h"
#include "tools/export/checkpoint/module_tree.h"
#include "tools/export/checkpoint/tensor.h"
#include "tools/export/checkpoint/torch_checkpoint.h"

namespace flipnet::tools {

struct CheckpointSource {
  std::string path;    // as given
  std::string format;  // "torch-zip", "safetensors", "gops-run"
  std::string sha256;  // hex SHA-256 of the checkpoint file read (for a GOPS run: the .pkl)
  TensorMap tensors;
  std::optional<GopsConfig> gops;
  ModuleTree modules;  // a whole-module pickle's classes and attributes; empty for a state dict
  std::string entry;   // what was read inside the file: "key 'model'", "whole module (...)"; ""
  std::vector<std::string> notes;  // what was chosen where the file left a choice, for the user
};

// A directory is read as a GOPS run (gops_iteration_file picks its apprfunc file, see
// select_gops_checkpoint); a file is recognised by its first bytes, never its extension. `choice`
// picks the state dict inside a torch.save wrapper dict (torch_checkpoint.h). Throws ToolError
// naming the file and the problem.
CheckpointSource read_checkpoint(const std::string& path_or_run_dir,
                                 const std::string& gops_iteration_file = "",
                                 const StateDictChoice& choice = {});

}  // namespace flipnet::tools

#include "tools/export/checkpoint/checkpoint_reader.h"

#include <filesystem>

#include "tools/common/file_bytes.h"
#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/checkpoint_format.h"
#include "tools/export/checkpoint/safetensors_file.h"
#include "tools/export/checkpoint/sha256_hex.h"
#include "tools/export/checkpoint/torch_checkpoint.h"

namespace flipnet::tools {

namespace {

void refuse_key(const StateDictChoice& choice, const std::string& path, const char* what) {
  if (!choice.key.empty())
    throw ToolError(path + ": --key " + choice.key +
                    " picks a state dict inside a torch.save "
                    "file, but this is " +
                    what);
}

}  // namespace

CheckpointSource read_checkpoint(const std::string& path_or_run_dir,
                                 const std::string& gops_iteration_file,
                                 const StateDictChoice& choice) {
  CheckpointSource source;
  source.path = path_or_run_dir;
  std::error_code ec;
  if (std::filesystem::is_directory(path_or_run_dir, ec)) {
    refuse_key(choice, path_or_run_dir, "a GOPS run folder (its apprfunc files are state dicts)");
    GopsRun run = read_gops_run(path_or_run_dir, gops_iteration_file);
    source.format = "gops-run";
    source.sha256 = sha256_hex(run.checkpoint_bytes);
    source.tensors = std::move(run.tensors);
    source.gops = std::move(run.config);
    source.notes.push_back("GOPS run: " + run.choice_note);
    return source;
  }
  if (!gops_iteration_file.empty()) {
    throw ToolError(path_or_run_dir + ": a GOPS iteration file ('" + gops_iteration_file +
                    "') can only be chosen for a GOPS run folder, and this is not a folder");
  }
  const std::vector<uint8_t> bytes = read_file_bytes(path_or_run_dir, kCheckpointFile);
  const CheckpointFormat format = detect_checkpoint_format(bytes);
  refuse_unreadable_format(format, bytes, path_or_run_dir);
  if (format == CheckpointFormat::kTorchZip) {
    source.format = "torch-zip";
    TorchCheckpoint read = read_torch_checkpoint(bytes, path_or_run_dir, choice);
    source.tensors = std::move(read.tensors);
    source.modules = std::move(read.modules);
    const std::string module =
        source.modules.empty() ? "" : "whole module (" + source.modules.at("").class_name + ")";
    source.entry = read.entry.empty()
                       ? module
                       : "key '" + read.entry + "'" + (module.empty() ? "" : ", ") + module;
    if (!read.note.empty()) source.notes.push_back(read.note);
  } else {
    refuse_key(choice, path_or_run_dir, "a safetensors file (one flat state dict)");
    source.format = "safetensors";
    source.tensors = read_safetensors(bytes, path_or_run_dir);
  }
  source.sha256 = sha256_hex(bytes);
  return source;
}

}  // namespace flipnet::tools

// A GOPS training run folder (docs/checkpoint-formats.md section 6): config.json plus
// apprfunc/apprfunc_<iteration>.pkl, each a torch.save zip of the whole ApproxContainer.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tools/export/checkpoint/tensor.h"

namespace flipnet::tools {

// clang-format off
struct GopsConfig {
  int obs_dim = 0, action_dim = 0;               // obsv_dim, action_dim
  std::vector<double> action_high, action_low;    // action_high_limit / action_low_limit (may be empty)
  std::string policy_func_type, policy_func_name; // "MLP"/"LipsNet", "DetermPolicy"/...
  std::vector<int> hidden_sizes;                  // policy_hidden_sizes
  std::string hidden_activation, output_activation = "linear";
  std::vector<double> obs_scale, obs_shift;       // may be empty; obs_scale may be a scalar in JSON -> broadcast to obs_dim
  std::optional<double> lips_eps;                 // policy_eps
  std::optional<bool> local_lips;                 // policy_local_lips
  std::vector<int> lips_hidden_sizes;             // policy_lips_hidden_sizes
  std::optional<bool> squash_action;              // policy_squash_action
  std::string act_distribution;                   // policy_act_distribution ("" if absent)
  std::string std_type;                           // policy_std_type ("" if absent: mlp_shared)
  std::string iteration_file;                     // which apprfunc file was read
};
// clang-format on

// The apprfunc file picked and why, for the user ("read apprfunc_8000_opt.pkl: ...").
struct GopsCheckpointChoice {
  std::string path;
  std::string note;  // "read apprfunc_8000.pkl, the highest N of ..."
};

struct GopsRun {
  GopsConfig config;
  std::string choice_note;                // GopsCheckpointChoice::note
  std::string checkpoint_path;            // run_dir/apprfunc/apprfunc_<iteration>.pkl
  std::vector<uint8_t> checkpoint_bytes;  // the bytes the tensors were read from
  TensorMap tensors;  // every key with its prefix ("policy.", "q.", ...); the caller picks
};

// Parses config.json. Required: obsv_dim, action_dim (positive integers), policy_func_type and
// policy_func_name (strings). Optional keys may be absent or null. A present key of the wrong
// JSON type is an error naming the key and the type expected; obs_scale / obs_shift may be a
// number (broadcast to obsv_dim) or a list of obsv_dim numbers; action limits must have
// action_dim entries. iteration_file is left empty.
GopsConfig read_gops_config(const std::string& config_path);
// The same on bytes already read; `config_path` names them in messages.
GopsConfig parse_gops_config(const std::vector<uint8_t>& bytes, const std::string& config_path);

// The apprfunc file to read: `iteration_file` if given (a name inside run_dir/apprfunc/, or a path
// to an existing file), else apprfunc_<N>.pkl with the highest N, else (a run holding only GOPS's
// best-return snapshots) apprfunc_<N>_opt.pkl with the highest N. N compares numerically.
GopsCheckpointChoice select_gops_checkpoint(const std::string& run_dir,
                                            const std::string& iteration_file);

// config + selected checkpoint, read as a torch.save zip.
GopsRun read_gops_run(const std::string& run_dir, const std::string& iteration_file = "");

}  // namespace flipnet::tools

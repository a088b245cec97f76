// The output map (docs/policy-semantics.md section 5) and its action limits. Limits come from
// --action-low/--action-high, else the checkpoint's act_low_lim/act_high_lim buffers (what GOPS
// multiplies with), else config.json action_low_limit/action_high_limit; buffers and config must
// agree. Default map: GOPS DetermPolicy MLP 'limits' (when limits are known); GOPS LipsNet
// 'limits' if policy_squash_action (else 'none'); FlipNet, plain MLPs and the public LipsNet
// 'none' (its squash_action is not in the state dict: a warning says so) — or 'limits' whenever
// --action-low/--action-high are given.
#pragma once

#include <string>
#include <vector>

#include "tools/export/checkpoint/checkpoint_reader.h"
#include "tools/export/export_options.h"
#include "tools/export/key_layout.h"
#include "tools/export/model_spec.h"

namespace flipnet::tools {

// Sets spec->output_map, action_low and action_high (empty unless the map is 'limits').
void settle_output_map(const TensorMap& tensors, const KeyLayout& layout, const GopsConfig* gops,
                       const ExportOptions& options, ModelSpec* spec,
                       std::vector<std::string>* warnings);

}  // namespace flipnet::tools

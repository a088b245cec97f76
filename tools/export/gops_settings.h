// A GOPS run's config.json against the checkpoint it came with: the network type and class must
// be one the runtime runs, and the sizes in the config must be those of the weights.
#pragma once

#include <optional>
#include <string>

#include "runtime/blob_format.h"
#include "tools/export/checkpoint/checkpoint_reader.h"
#include "tools/export/key_layout.h"
#include "tools/export/model_spec.h"

namespace flipnet::tools {

// A config.json activation name ("relu", "linear", ...); nullopt if the config has none.
std::optional<blob::Activation> gops_activation(const std::string& name, const char* key);

// policy_func_type/policy_func_name against the key layout; throws ToolError on a mismatch or a
// policy class the runtime cannot run (StochaPolicy, FiniteHorizonFullPolicy, ...).
void check_gops_layout(const GopsConfig& config, const KeyLayout& layout);

// FiniteHorizonPolicy: folds its constant time input (1.0, appended last) into the first bias.
// Then checks policy_hidden_sizes, obsv_dim, action_dim and the LipsNet K settings against the
// layers. Call before obs_dim/action_dim are taken from the layers.
void apply_gops_shapes(const GopsConfig& config, ModelSpec* spec);

}  // namespace flipnet::tools

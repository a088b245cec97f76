// The activations of an nn.Sequential whose module classes are known (a whole-module pickle,
// module_tree.h): the module after each nn.Linear is what the Sequential applies to its output,
// so a chain's activations are facts there, not guesses. Dropout (and AlphaDropout) is the
// identity at inference, as is nn.Identity.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runtime/blob_format.h"
#include "tools/export/checkpoint/module_tree.h"

namespace flipnet::tools {

// The activation after each Linear at `linear_indices` of the Sequential at `container` ("" for
// the root, "policy.pi"); nullopt when the tree has no nn.Sequential there (a state dict, an
// nn.ModuleList whose forward is unknown). Throws ToolError naming the module for anything the
// runtime does not compute: an unsupported class, two activations between two Linear layers,
// an activation before the first, a parameter other than the runtime's (LeakyReLU(0.2),
// GELU(approximate='tanh')).
std::optional<std::vector<blob::Activation>> sequential_activations(
    const ModuleTree& modules, const std::string& container,
    const std::vector<int>& linear_indices);

}  // namespace flipnet::tools

// Activation names as the command line and GOPS config.json spell them, and back.
#pragma once

#include <optional>
#include <string>

#include "runtime/blob_format.h"

namespace flipnet::tools {

// relu leaky_relu elu selu gelu silu tanh sigmoid softplus identity, GOPS 'linear' for identity,
// and PyTorch's class names (LeakyReLU, nn.GELU, torch.nn.SiLU, ...), case-insensitive. A
// parameter in parentheses must be the one the runtime computes (LeakyReLU(0.01), ELU(1.0),
// Softplus(beta=1)). Throws ToolError naming `what` (e.g. "--activation") otherwise.
blob::Activation parse_activation(const std::string& name, const std::string& what);

// The activation of a torch.nn module class as a whole-module pickle names it
// ("torch.nn.modules.activation ReLU", "torch.nn.modules.linear Identity"); nullopt for others.
std::optional<blob::Activation> activation_of_torch_class(const std::string& class_name);

// The canonical command-line name ("identity" for kIdentity).
const char* activation_flag_name(blob::Activation activation);

}  // namespace flipnet::tools

// Which GLOBAL names (module, name) the restricted unpickler accepts, and what each stands for.
// Nothing is ever imported or called: a state dict needs a few torch helpers, recognised by name
// and turned into inert values; a whole module (torch.save(model)) also names its classes, which
// stay names (docs/checkpoint-formats.md section 4). Every other name is refused.
#pragma once

#include <optional>
#include <string>

namespace flipnet::tools {

enum class PickleGlobal {
  kOrderedDict,            // collections OrderedDict
  kRebuildTensor,          // torch._utils _rebuild_tensor_v2
  kRebuildParameter,       // torch._utils _rebuild_parameter
  kRebuildParameterState,  // torch._utils _rebuild_parameter_with_state
  kStorageClass,           // torch <Type>Storage
  kSet,                    // builtins set (a module's _non_persistent_buffers_set)
  kReconstructor,          // copyreg _reconstructor (protocol 0/1 objects)
  kObjectBase,             // builtins object (_reconstructor's second argument)
  kClass,                  // a class name (torch.nn.modules.linear Linear, __main__ Actor)
};

// What (module, name) is, or nullopt if it is refused. A class is a CapWords name outside
// Python's standard library, numpy and torch proper (torch.nn.* classes are accepted).
std::optional<PickleGlobal> classify_pickle_global(const std::string& module,
                                                   const std::string& name);

// The refusal: "pickle GLOBAL 'posix system' is not allowed (allowed: ...)" and why, when the
// name is recognisable (numpy, quantized tensors, untyped storages, optimizers ...).
std::string refused_global_message(const std::string& module, const std::string& name);

}  // namespace flipnet::tools

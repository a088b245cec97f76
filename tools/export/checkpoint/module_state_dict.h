// torch.save(model) of a whole nn.Module, read without running it: each module object's BUILD
// state (its __dict__) holds _parameters, _buffers and _modules; walking them gives the keys
// model.state_dict() would give ("pi.0.weight"), and the classes and plain attributes of every
// submodule (module_tree.h). Parameters and buffers that are None are skipped, as are buffers
// named in _non_persistent_buffers_set, as state_dict() does.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "tools/export/checkpoint/module_tree.h"
#include "tools/export/checkpoint/pickle_machine.h"

namespace flipnet::tools {

struct ModuleStateDict {
  std::vector<std::pair<std::string, const TensorRef*>> tensors;  // state_dict() key, tensor
  ModuleTree modules;
};

// An object whose __dict__ has _parameters, _buffers and _modules dicts.
bool is_module_object(const PickleValue& value);

// Throws ToolError, starting with `where`, naming the module path of anything that is not a
// tensor where a tensor must be, a submodule that is not a module, or nesting deeper than 64.
ModuleStateDict walk_module(const PickleValue& module, const std::string& where);

}  // namespace flipnet::tools

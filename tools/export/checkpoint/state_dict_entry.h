// Where the state dict is in what torch.save wrote: the top level itself (a dict of tensors, or
// a whole module), or a value inside a wrapper dict such as a training checkpoint's
// {'model': state_dict, 'optimizer': ..., 'epoch': 7}, named by its key path ("model",
// "actor/state_dict"). Optimizer state dicts (with 'state' and 'param_groups'), numbers, strings
// and lists are left alone: read inertly by the unpickler, never looked into.
#pragma once

#include <string>
#include <vector>

#include "tools/export/checkpoint/pickle_machine.h"

namespace flipnet::tools {

struct StateDictEntry {
  std::string path;  // key path inside the wrapper, '/' between levels; "" for the top level
  const PickleValue* value = nullptr;  // a dict of tensors, or a module object
};

// A non-empty dict whose keys are all str and whose values are all tensors.
bool is_tensor_dict(const PickleValue& value);

// Every state dict or module inside the wrapper dict `root`, depth first in key order, at most
// 8 levels down.
std::vector<StateDictEntry> find_state_dicts(const PickleValue& root);

// "'model' (state dict, 6 tensors), 'optimizer' (optimizer state), 'epoch' (int)" for messages.
std::string describe_wrapper(const PickleValue& root);

}  // namespace flipnet::tools

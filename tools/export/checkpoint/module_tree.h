// What a whole-module pickle (torch.save(model)) says beyond its tensors: each submodule's class
// name and its plain attributes (LeakyReLU.negative_slope, GELU.approximate, Dropout.p, a GOPS
// policy's std_type), by dotted path as in the state dict keys ("" is the root, "pi.1" is
// module 1 of the Sequential "pi"). A state dict has none of this: the tree is then empty.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace flipnet::tools {

struct ModuleRecord {
  std::string class_name;                    // "torch.nn.modules.activation ReLU" (module, class)
  std::vector<std::string> children;         // _modules names, in order
  std::map<std::string, double> numbers;     // bool, int and float attributes
  std::map<std::string, std::string> texts;  // str attributes; class references as "module Name"
};

using ModuleTree = std::map<std::string, ModuleRecord>;

}  // namespace flipnet::tools

#include "tools/export/checkpoint/pickle_globals.h"

#include <cctype>

#include "tools/common/printable_text.h"
#include "tools/export/checkpoint/element_type.h"

namespace flipnet::tools {
namespace {

const char kAllowedGlobals[] =
    "allowed: collections OrderedDict, torch._utils _rebuild_tensor_v2, torch._utils "
    "_rebuild_parameter, torch._utils _rebuild_parameter_with_state, torch <Type>Storage, and "
    "for whole modules builtins set, copyreg _reconstructor, builtins object and class names "
    "outside the standard library";

// Top-level packages whose names are never module classes: the standard library's callables
// and containers, numpy, and torch itself outside torch.nn.
const char* const kNotModuleClasses[] = {"__builtin__",
                                         "builtins",
                                         "os",
                                         "posix",
                                         "nt",
                                         "subprocess",
                                         "sys",
                                         "shutil",
                                         "socket",
                                         "pickle",
                                         "copyreg",
                                         "copy_reg",
                                         "importlib",
                                         "runpy",
                                         "code",
                                         "codeop",
                                         "ctypes",
                                         "io",
                                         "types",
                                         "functools",
                                         "operator",
                                         "itertools",
                                         "multiprocessing",
                                         "threading",
                                         "signal",
                                         "pty",
                                         "platform",
                                         "webbrowser",
                                         "tempfile",
                                         "pathlib",
                                         "glob",
                                         "urllib",
                                         "http",
                                         "asyncio",
                                         "inspect",
                                         "marshal",
                                         "zipimport",
                                         "collections",
                                         "numpy",
                                         "pandas",
                                         "torch",
                                         "typing",
                                         "contextlib",
                                         "abc",
                                         "weakref",
                                         "gc",
                                         "ssl",
                                         "select"};

bool is_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

bool is_dotted_identifier(const std::string& s) {
  size_t start = 0;
  while (true) {
    const size_t dot = s.find('.', start);
    if (!is_identifier(s.substr(start, dot == std::string::npos ? dot : dot - start))) return false;
    if (dot == std::string::npos) return true;
    start = dot + 1;
  }
}

// CapWords, optionally private: Linear, _SpectralNorm.
bool is_class_name(const std::string& name) {
  size_t first = name.find_first_not_of('_');
  return is_identifier(name) && first != std::string::npos &&
         std::isupper(static_cast<unsigned char>(name[first]));
}

bool is_module_class(const std::string& module, const std::string& name) {
  if (!is_class_name(name) || !is_dotted_identifier(module)) return false;
  if (module.rfind("torch.nn.", 0) == 0) return true;
  const std::string top = module.substr(0, module.find('.'));
  for (const char* refused : kNotModuleClasses) {
    if (top == refused) return false;
  }
  return true;
}

// Why a refused GLOBAL is there, when it is recognisable.
std::string refusal_hint(const std::string& module, const std::string& name) {
  if (module == "torch" && name == "UntypedStorage") {
    return "; untyped storages (float8 and other types without a torch.<Type>Storage class) "
           "cannot be read; convert the tensors to float32 before saving";
  }
  if (module == "torch._utils" && name == "_rebuild_tensor_v3") {
    return "; this tensor type (float8 or newer) cannot be read; convert the tensors to float32 "
           "before saving";
  }
  if ((module == "torch._utils" && name.find("qtensor") != std::string::npos) ||
      (module == "torch" && name.rfind("Q", 0) == 0 && name.find("Storage") != std::string::npos)) {
    return "; quantized tensors are not supported; save the float model's state_dict()";
  }
  if (module.rfind("numpy", 0) == 0) {
    return "; numpy arrays are not supported; store torch tensors in the state dict";
  }
  if (module.rfind("torch.optim", 0) == 0) {
    return "; an optimizer object (not its state_dict()) cannot be read; save "
           "model.state_dict(), or a dict holding it";
  }
  const bool class_like = !name.empty() && name[0] >= 'A' && name[0] <= 'Z';
  if (module.rfind("torch.nn", 0) == 0 || module == "__main__" || class_like) {
    return "; a whole module is read only when it holds nothing but modules, tensors and plain "
           "values; save model.state_dict() instead: torch.save(model.state_dict(), path)";
  }
  return "";
}

}  // namespace

std::optional<PickleGlobal> classify_pickle_global(const std::string& module,
                                                   const std::string& name) {
  if (module == "collections" && name == "OrderedDict") return PickleGlobal::kOrderedDict;
  if (module == "torch._utils") {
    if (name == "_rebuild_tensor_v2") return PickleGlobal::kRebuildTensor;
    if (name == "_rebuild_parameter") return PickleGlobal::kRebuildParameter;
    if (name == "_rebuild_parameter_with_state") return PickleGlobal::kRebuildParameterState;
  }
  if (module == "torch" && storage_class_type(name).has_value()) return PickleGlobal::kStorageClass;
  const bool builtins = module == "builtins" || module == "__builtin__";
  if (builtins && name == "set") return PickleGlobal::kSet;
  if (builtins && name == "object") return PickleGlobal::kObjectBase;
  if ((module == "copyreg" || module == "copy_reg") && name == "_reconstructor")
    return PickleGlobal::kReconstructor;
  if (is_module_class(module, name)) return PickleGlobal::kClass;
  return std::nullopt;
}

std::string refused_global_message(const std::string& module, const std::string& name) {
  return "pickle GLOBAL '" + printable(module) + " " + printable(name) + "' is not allowed (" +
         kAllowedGlobals + ")" + refusal_hint(module, name);
}

}  // namespace flipnet::tools

#include "tools/export/checkpoint/module_state_dict.h"

#include <algorithm>

#include "tools/common/printable_text.h"
#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/checkpoint_limits.h"

namespace flipnet::tools {
namespace {

using Kind = PickleValue::Kind;

constexpr int kMaxDepth = 64;  // nn.Module nesting; a cycle through the memo would not end
// Modules visited, a submodule shared through the memo counted each time it is reached (a chain
// of shared pairs would double at every level). A humanoid policy has tens; a large language
// model a few thousand.
constexpr size_t kMaxModulesVisited = 65'536;
// Text attributes kept: the exporter reads words ("tanh") and class names from them.
constexpr size_t kMaxAttributeTextBytes = 256;

const PickleValue* attribute(const PickleValue& object, const std::string& name) {
  if (object.kind != Kind::kObject || object.object_state == nullptr) return nullptr;
  for (const auto& [key, value] : object.object_state->dict->entries) {
    if (key->kind == Kind::kString && key->text == name) return value;
  }
  return nullptr;
}

class ModuleWalker {
 public:
  explicit ModuleWalker(std::string where) : where_(std::move(where)) {}

  void walk(const PickleValue& module, const std::string& path, int depth) {
    const std::string shown = path.empty() ? "the top-level module" : "module '" + path + "'";
    if (depth > kMaxDepth)
      throw ToolError(where_ + ": modules nested deeper than " + std::to_string(kMaxDepth) +
                      " at " + shown);
    if (++visited_ > kMaxModulesVisited)
      throw ToolError(where_ + ": more than " + std::to_string(kMaxModulesVisited) +
                      " modules reached at " + shown + "; the limit is " +
                      std::to_string(kMaxModulesVisited));
    ModuleRecord& record = out_.modules[path];
    record.class_name = pickle_class_name(module);
    for (const auto& [key, value] : module.object_state->dict->entries) {
      if (key->kind != Kind::kString) continue;
      add_attribute(&record, key->text, *value);
    }
    const PickleValue* skipped = attribute(module, "_non_persistent_buffers_set");
    add_tensors(module, "_parameters", path, shown, nullptr);
    add_tensors(module, "_buffers", path, shown, skipped);
    for (const auto& [key, child] : attribute(module, "_modules")->dict->entries) {
      if (key->kind != Kind::kString)
        throw ToolError(where_ + ": " + shown + " has a submodule whose name is not a str");
      if (child->kind == Kind::kNone) continue;
      if (path.size() + key->text.size() >= kMaxTensorNameBytes)
        throw ToolError(where_ + ": " + shown + " has a submodule '" +
                        printable(key->text.substr(0, 40)) + "' whose path is longer than " +
                        std::to_string(kMaxTensorNameBytes) + " bytes; the limit is " +
                        std::to_string(kMaxTensorNameBytes));
      const std::string child_path = path.empty() ? key->text : path + "." + key->text;
      if (!is_module_object(*child))
        throw ToolError(where_ + ": submodule '" + printable(child_path) + "' is a " +
                        pickle_kind_name(child->kind) +
                        (child->kind == Kind::kObject
                             ? " of class '" + printable(pickle_class_name(*child)) + "'"
                             : std::string()) +
                        ", not a torch.nn.Module");
      out_.modules[path].children.push_back(key->text);
      walk(*child, child_path, depth + 1);
    }
  }

  ModuleStateDict take() { return std::move(out_); }

 private:
  // Plain values say how a module computes (LeakyReLU.negative_slope, GELU.approximate).
  static void add_attribute(ModuleRecord* record, const std::string& name, const PickleValue& v) {
    switch (v.kind) {
      case Kind::kBool:
        record->numbers[name] = v.boolean ? 1.0 : 0.0;
        break;
      case Kind::kInt:
        record->numbers[name] = static_cast<double>(v.integer);
        break;
      case Kind::kFloat:
        record->numbers[name] = v.real;
        break;
      case Kind::kString:
        if (v.text.size() <= kMaxAttributeTextBytes) record->texts[name] = v.text;
        break;
      case Kind::kClass:
        record->texts[name] = pickle_class_name(v);
        break;
      default:
        break;
    }
  }

  void add_tensors(const PickleValue& module, const char* field, const std::string& path,
                   const std::string& shown, const PickleValue* skipped) {
    for (const auto& [key, value] : attribute(module, field)->dict->entries) {
      if (key->kind != Kind::kString)
        throw ToolError(where_ + ": " + shown + " has a " + field + " name that is not a str");
      if (value->kind == Kind::kNone) continue;  // register_buffer(name, None), bias=False
      const std::string& key_text = key->text;   // C++17 lambdas cannot capture a binding
      const bool not_persistent =
          skipped != nullptr &&
          std::any_of(skipped->items.begin(), skipped->items.end(), [&](const PickleValue* s) {
            return s->kind == Kind::kString && s->text == key_text;
          });
      if (not_persistent) continue;
      const std::string name = path.empty() ? key->text : path + "." + key->text;
      if (value->kind != Kind::kTensor)
        throw ToolError(where_ + ": " + field + " entry '" + printable(name) + "' is a " +
                        pickle_kind_name(value->kind) + ", not a tensor");
      out_.tensors.emplace_back(name, value->tensor.get());
    }
  }

  std::string where_;
  ModuleStateDict out_;
  size_t visited_ = 0;
};

}  // namespace

bool is_module_object(const PickleValue& value) {
  for (const char* field : {"_parameters", "_buffers", "_modules"}) {
    const PickleValue* v = attribute(value, field);
    if (v == nullptr || !v->is_dict()) return false;
  }
  return true;
}

ModuleStateDict walk_module(const PickleValue& module, const std::string& where) {
  if (!is_module_object(module))
    throw ToolError(where + ": the object of class '" + printable(pickle_class_name(module)) +
                    "' is not a torch.nn.Module (its __dict__ has no _parameters, _buffers and "
                    "_modules)");
  ModuleWalker walker(where);
  walker.walk(module, "", 0);
  return walker.take();
}

}  // namespace flipnet::tools

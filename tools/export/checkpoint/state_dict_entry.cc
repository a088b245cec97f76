#include "tools/export/checkpoint/state_dict_entry.h"

#include <set>

#include "tools/common/printable_text.h"
#include "tools/export/checkpoint/module_state_dict.h"

namespace flipnet::tools {
namespace {

using Kind = PickleValue::Kind;

constexpr int kMaxDepth = 8;

bool has_str_key(const PickleValue& dict, const char* name) {
  for (const auto& [key, value] : dict.dict->entries) {
    if (key->kind == Kind::kString && key->text == name) return true;
  }
  return false;
}

bool is_optimizer_state(const PickleValue& v) {
  return v.is_dict() && has_str_key(v, "state") && has_str_key(v, "param_groups");
}

void collect(const PickleValue& dict, const std::string& path, int depth,
             std::set<const PickleValue*>* seen, std::vector<StateDictEntry>* out) {
  if (depth > kMaxDepth || !seen->insert(&dict).second) return;
  for (const auto& [key, value] : dict.dict->entries) {
    if (key->kind != Kind::kString) continue;
    const std::string here = path.empty() ? key->text : path + "/" + key->text;
    if (is_tensor_dict(*value) || is_module_object(*value)) {
      out->push_back({here, value});
    } else if (value->is_dict() && !is_optimizer_state(*value)) {
      collect(*value, here, depth + 1, seen, out);
    }
  }
}

std::string describe_value(const PickleValue& v) {
  if (is_tensor_dict(v))
    return "state dict, " + std::to_string(v.dict->entries.size()) + " tensors";
  if (is_module_object(v)) return "module " + pickle_class_name(v);
  if (is_optimizer_state(v)) return "optimizer state";
  if (v.kind == Kind::kObject) return "object " + pickle_class_name(v);
  return pickle_kind_name(v.kind);
}

}  // namespace

bool is_tensor_dict(const PickleValue& value) {
  if (!value.is_dict() || value.dict->entries.empty()) return false;
  for (const auto& [key, v] : value.dict->entries) {
    if (key->kind != Kind::kString || v->kind != Kind::kTensor) return false;
  }
  return true;
}

std::vector<StateDictEntry> find_state_dicts(const PickleValue& root) {
  std::vector<StateDictEntry> out;
  std::set<const PickleValue*> seen;
  if (root.is_dict()) collect(root, "", 0, &seen, &out);
  return out;
}

std::string describe_wrapper(const PickleValue& root) {
  std::string out;
  size_t n = 0;
  for (const auto& [key, value] : root.dict->entries) {
    if (++n > 12) {
      out += ", ... (" + std::to_string(root.dict->entries.size()) + " entries)";
      break;
    }
    const std::string name = key->kind == Kind::kString ? "'" + printable(key->text) + "'"
                                                        : std::string(pickle_kind_name(key->kind));
    out += (out.empty() ? "" : ", ") + name + " (" + describe_value(*value) + ")";
  }
  return out.empty() ? "nothing" : out;
}

}  // namespace flipnet::tools

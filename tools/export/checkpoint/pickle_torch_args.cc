#include "tools/export/checkpoint/pickle_torch_args.h"

namespace flipnet::tools {
namespace {

using Kind = PickleValue::Kind;

// "" and the ints of a tuple, or the error.
std::string int_tuple(const PickleValue& v, const char* what, std::vector<int64_t>* out) {
  if (v.kind != Kind::kTuple) return std::string("_rebuild_tensor_v2 ") + what + " is not a tuple";
  for (const PickleValue* item : v.items) {
    if (item->kind != Kind::kInt)
      return std::string("_rebuild_tensor_v2 ") + what + " holds a non-int";
    out->push_back(item->integer);
  }
  return "";
}

}  // namespace

std::string read_storage_id(const PickleValue& pid, StorageRef* out) {
  if (pid.kind != Kind::kTuple || pid.items.empty() || pid.items[0]->kind != Kind::kString ||
      pid.items[0]->text != "storage") {
    return "persistent id is not a ('storage', ...) tuple";
  }
  if (pid.items.size() == 6) {
    return "persistent id has 6 fields (legacy pre-1.6 format); re-save with torch>=1.6 torch.save";
  }
  if (pid.items.size() != 5) {
    return "storage persistent id has " + std::to_string(pid.items.size()) +
           " fields, expected 5 ('storage', class, key, location, numel)";
  }
  const PickleValue& cls = *pid.items[1];
  const PickleValue& key = *pid.items[2];
  const PickleValue& location = *pid.items[3];
  const PickleValue& numel = *pid.items[4];
  if (cls.kind != Kind::kGlobal || cls.module != "torch" || !storage_class_type(cls.text)) {
    return "storage persistent id does not name a torch <Type>Storage class";
  }
  if (key.kind != Kind::kString) return "storage key is not a str";
  if (location.kind != Kind::kString) return "storage location is not a str";
  if (numel.kind != Kind::kInt || numel.integer < 0)
    return "storage numel is not a non-negative int";
  out->type = *storage_class_type(cls.text);
  out->class_name = cls.text;
  out->key = key.text;
  out->location = location.text;
  out->numel = numel.integer;
  return "";
}

std::string read_tensor_args(const PickleValue& args, TensorRef* out) {
  if (args.items.size() != 6 && args.items.size() != 7) {
    return "_rebuild_tensor_v2 takes 6 or 7 arguments, got " + std::to_string(args.items.size());
  }
  const PickleValue& storage = *args.items[0];
  const PickleValue& offset = *args.items[1];
  const PickleValue& requires_grad = *args.items[4];
  const PickleValue& hooks = *args.items[5];
  if (storage.kind != Kind::kStorage) {
    return std::string("_rebuild_tensor_v2 argument 1 is a ") + pickle_kind_name(storage.kind) +
           ", not a storage";
  }
  if (offset.kind != Kind::kInt) return "_rebuild_tensor_v2 storage_offset is not an int";
  out->storage = &storage;
  out->storage_offset = offset.integer;
  for (const std::string& error : {int_tuple(*args.items[2], "size", &out->size),
                                   int_tuple(*args.items[3], "stride", &out->stride)}) {
    if (!error.empty()) return error;
  }
  if (out->size.size() != out->stride.size()) {
    return "_rebuild_tensor_v2 size has " + std::to_string(out->size.size()) +
           " dimensions but stride has " + std::to_string(out->stride.size());
  }
  if (requires_grad.kind != Kind::kBool) return "_rebuild_tensor_v2 requires_grad is not a bool";
  if (!hooks.is_dict()) return "_rebuild_tensor_v2 backward_hooks is not an OrderedDict";
  if (args.items.size() == 7) {
    const PickleValue& metadata = *args.items[6];
    const bool empty =
        metadata.kind == Kind::kNone || (metadata.is_dict() && metadata.dict->entries.empty());
    if (!empty) {
      return "_rebuild_tensor_v2 tensor metadata (conjugate/negative bits) is not supported; call "
             "resolve_conj()/resolve_neg() before saving";
    }
  }
  return "";
}

}  // namespace flipnet::tools

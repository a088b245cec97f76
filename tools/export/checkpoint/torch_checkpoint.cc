#include "tools/export/checkpoint/torch_checkpoint.h"

#include <algorithm>
#include <map>

#include "tools/common/printable_text.h"
#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/checkpoint_limits.h"
#include "tools/export/checkpoint/element_type.h"
#include "tools/export/checkpoint/module_state_dict.h"
#include "tools/export/checkpoint/pickle_machine.h"
#include "tools/export/checkpoint/state_dict_entry.h"
#include "tools/export/checkpoint/tensor_shape.h"
#include "tools/export/checkpoint/zip_archive.h"

namespace flipnet::tools {
namespace {

using Kind = PickleValue::Kind;

std::string trimmed(const std::vector<uint8_t>& bytes) {
  std::string text(bytes.begin(), bytes.end());
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) {
    text.pop_back();
  }
  return text;
}

// Records newer PyTorch versions add; none is required (1.6-2.0 files have none of them).
void check_format_records(const ZipArchive& zip) {
  const std::string& name = zip.display_name();
  if (zip.has_record("byteorder")) {
    const std::string order = trimmed(zip.read_record("byteorder"));
    if (order == "big") {
      throw ToolError(name +
                      ": record 'byteorder' says 'big': big-endian storages are not "
                      "supported; load and re-save the checkpoint on a little-endian machine");
    }
    if (order != "little") {
      throw ToolError(name + ": record 'byteorder' is '" + printable(order) +
                      "', expected 'little'");
    }
  }
  if (zip.has_record(".format_version")) {
    // 1 only says storages are written in numeric key order; records are looked up by key.
    const std::string version = trimmed(zip.read_record(".format_version"));
    if (version != "1") {
      throw ToolError(name + ": record '.format_version' is '" + printable(version) +
                      "'; this reader knows format version 1 (PyTorch <= 2.7)");
    }
  }
  // .storage_alignment is not needed: record data is located through the zip directory and
  // copied, never assumed aligned.
}

struct LoadedStorage {
  const StorageRef* ref = nullptr;
  std::vector<uint8_t> bytes;
};

class TensorBuilder {
 public:
  explicit TensorBuilder(const ZipArchive& zip) : zip_(zip) {}

  Tensor build(const std::string& key, const TensorRef& ref) {
    const std::string where = zip_.display_name() + ": tensor '" + printable(key) + "'";
    const StorageRef& storage = *ref.storage->storage;
    const LoadedStorage& loaded = load(where, storage);

    if (ref.storage_offset < 0) {
      throw ToolError(where + ": negative storage offset " + std::to_string(ref.storage_offset));
    }
    for (size_t d = 0; d < ref.size.size(); ++d) {
      if (ref.size[d] < 0) throw ToolError(where + ": negative size " + shape_to_string(ref.size));
      if (ref.stride[d] < 0) {
        throw ToolError(where + ": negative stride " + shape_to_string(ref.stride) +
                        " (flipped views are not supported; save a .contiguous() copy)");
      }
    }
    const std::optional<int64_t> count = checked_element_count(ref.size);
    if (!count) {
      throw ToolError(where + ": size " + shape_to_string(ref.size) + " has more than " +
                      std::to_string(kMaxTensorElements) + " elements");
    }
    const std::string view = "view (size " + shape_to_string(ref.size) + ", stride " +
                             shape_to_string(ref.stride) + ", offset " +
                             std::to_string(ref.storage_offset) + ")";
    if (*count > 0) {
      // Last element = offset + sum (size_k - 1) * stride_k; must lie inside the storage.
      int64_t last = ref.storage_offset;
      for (size_t d = 0; d < ref.size.size(); ++d) {
        int64_t step;
        if (__builtin_mul_overflow(ref.size[d] - 1, ref.stride[d], &step) ||
            __builtin_add_overflow(last, step, &last)) {
          throw ToolError(where + ": " + view + " overflows");
        }
      }
      if (last >= storage.numel) {
        throw ToolError(where + ": " + view + " reaches element " + std::to_string(last) +
                        " of storage '" + printable(storage.key) + "', which holds " +
                        std::to_string(storage.numel) + " elements");
      }
    }

    Tensor tensor;
    tensor.shape = ref.size;
    tensor.source_dtype = element_type_name(storage.type);
    const size_t parts = element_parts(storage.type);
    const size_t element_bytes = element_size(storage.type);
    if (parts == 2) tensor.shape.push_back(2);  // complex as (..., 2): re, im
    tensor.values.resize(static_cast<size_t>(*count) * parts);

    // Walk the indices in row-major order with an odometer; `index` follows in storage elements.
    const size_t rank = ref.size.size();
    std::vector<int64_t> position(rank, 0);
    int64_t index = ref.storage_offset;
    for (int64_t n = 0; n < *count; ++n) {
      decode_element(loaded.bytes.data() + static_cast<size_t>(index) * element_bytes, storage.type,
                     tensor.values.data() + static_cast<size_t>(n) * parts);
      for (size_t d = rank; d-- > 0;) {
        if (++position[d] < ref.size[d]) {
          index += ref.stride[d];
          break;
        }
        index -= (position[d] - 1) * ref.stride[d];
        position[d] = 0;
      }
    }
    return tensor;
  }

 private:
  // Each storage is read once; views share it. The record must hold exactly numel elements.
  const LoadedStorage& load(const std::string& where, const StorageRef& storage) {
    const auto found = storages_.find(storage.key);
    if (found != storages_.end()) {
      const StorageRef& first = *found->second.ref;
      if (first.type != storage.type || first.numel != storage.numel) {
        throw ToolError(where + ": storage '" + printable(storage.key) + "' is referenced as " +
                        storage.class_name + " of " + std::to_string(storage.numel) +
                        " elements and elsewhere as " + first.class_name + " of " +
                        std::to_string(first.numel));
      }
      return found->second;
    }
    const std::string record = "data/" + storage.key;
    const std::optional<uint64_t> size = zip_.record_size(record);
    if (!size) {
      throw ToolError(where + ": storage record '" + zip_.prefix() + printable(record) +
                      "' is missing");
    }
    uint64_t expected;
    if (__builtin_mul_overflow(static_cast<uint64_t>(storage.numel),
                               static_cast<uint64_t>(element_size(storage.type)), &expected) ||
        expected != *size) {
      throw ToolError(where + ": storage record '" + zip_.prefix() + printable(record) + "' has " +
                      std::to_string(*size) + " bytes, but " + storage.class_name + " of " +
                      std::to_string(storage.numel) + " elements needs " +
                      std::to_string(static_cast<uint64_t>(storage.numel)) + " x " +
                      std::to_string(element_size(storage.type)));
    }
    LoadedStorage& loaded = storages_[storage.key];
    loaded.ref = &storage;
    loaded.bytes = zip_.read_record(record);
    return loaded;
  }

  const ZipArchive& zip_;
  std::map<std::string, LoadedStorage> storages_;
};

}  // namespace

namespace {

// Names and shapes of a state dict, for StateDictChoice::recognised.
TensorMap names_and_shapes(const std::vector<std::pair<std::string, const TensorRef*>>& refs) {
  TensorMap out;
  for (const auto& [key, ref] : refs) out[key].shape = ref->size;
  return out;
}

struct Entry {
  std::vector<std::pair<std::string, const TensorRef*>> tensors;
  ModuleTree modules;
  std::string what;  // "state dict" or "module <class>"
};

// Names are checked before detection scans them, and the tensor count before any is built.
void check_entry_bounds(const Entry& e, const std::string& where) {
  check_tensor_count(e.tensors.size(), where);
  for (const auto& [key, ref] : e.tensors) check_tensor_name(key, where);
}

Entry open_entry(const PickleValue& value, const std::string& where) {
  Entry e;
  if (is_module_object(value)) {
    ModuleStateDict walked = walk_module(value, where);
    e.tensors = std::move(walked.tensors);
    e.modules = std::move(walked.modules);
    e.what = "whole module (" + pickle_class_name(value) + ")";
    check_entry_bounds(e, where);
    return e;
  }
  for (const auto& [key, v] : value.dict->entries) {
    if (key->kind != Kind::kString) {
      throw ToolError(where + ": state dict key of type " + pickle_kind_name(key->kind) +
                      " (keys must be parameter names)");
    }
    if (v->kind != Kind::kTensor) {
      throw ToolError(where + ": state dict entry '" + printable(key->text) + "' has type " +
                      pickle_kind_name(v->kind) + ", not tensor");
    }
    e.tensors.emplace_back(key->text, v->tensor.get());
  }
  e.what = "state dict";
  check_entry_bounds(e, where);
  return e;
}

std::string list_entries(const std::vector<StateDictEntry>& entries) {
  std::string out;
  for (const auto& e : entries) out += (out.empty() ? "'" : ", '") + printable(e.path) + "'";
  return out;
}

// The wrapper entry to read: --key, else the one the detection recognises.
const StateDictEntry& choose_entry(const std::vector<StateDictEntry>& entries,
                                   const PickleValue& root, const StateDictChoice& choice,
                                   const std::string& where) {
  const std::string holds = "; the file holds " + describe_wrapper(root) +
                            (entries.empty() ? "" : ", state dicts " + list_entries(entries));
  if (!choice.key.empty()) {
    std::vector<const StateDictEntry*> under;
    for (const auto& e : entries) {
      if (e.path == choice.key) return e;
      if (e.path.compare(0, choice.key.size() + 1, choice.key + "/") == 0) under.push_back(&e);
    }
    if (under.size() == 1) return *under.front();
    throw ToolError(where + ": --key " + printable(choice.key) +
                    (under.empty() ? " names no state dict or module"
                                   : " holds several state dicts; name one with its full path") +
                    holds);
  }
  if (entries.empty())
    throw ToolError(where + ": holds no state dict (a dict of tensors) and no module" + holds);
  std::vector<const StateDictEntry*> accepted;
  for (const auto& e : entries) {
    if (!choice.recognised ||
        choice.recognised(e.path, names_and_shapes(open_entry(*e.value, where).tensors)))
      accepted.push_back(&e);
  }
  if (accepted.size() == 1) return *accepted.front();
  if (accepted.empty())
    throw ToolError(where + ": none of the state dicts " + list_entries(entries) +
                    " holds a policy layout the exporter knows; choose one with --key NAME to "
                    "see why");
  std::string names;
  for (const StateDictEntry* e : accepted) names += (names.empty() ? "'" : ", '") + e->path + "'";
  throw ToolError(where + ": several state dicts hold a policy: " + names +
                  "; choose one with --key NAME");
}

}  // namespace

TorchCheckpoint read_torch_checkpoint(const std::vector<uint8_t>& bytes,
                                      const std::string& display_name,
                                      const StateDictChoice& choice) {
  const ZipArchive zip(bytes, display_name);
  bool torchscript = zip.has_record("constants.pkl");
  for (const std::string& record : zip.record_names()) {
    if (record.rfind("code/", 0) == 0) torchscript = true;
  }
  if (torchscript) {
    throw ToolError(display_name +
                    ": this is a TorchScript archive (torch.jit.save), not a "
                    "state dict; save the eager model's weights instead: "
                    "torch.save(model.state_dict(), path)");
  }
  check_format_records(zip);
  if (!zip.has_record("data.pkl")) {
    throw ToolError(display_name + ": zip has no record '" + zip.prefix() +
                    "data.pkl'; not a torch.save checkpoint");
  }
  const std::vector<uint8_t> pickle = zip.read_record("data.pkl");
  const PickleTree tree = unpickle(pickle.data(), pickle.size(), display_name + ": data.pkl");
  const PickleValue& root = tree.root();

  TorchCheckpoint out;
  Entry entry;
  const bool plain_dict =
      root.is_dict() &&
      std::all_of(root.dict->entries.begin(), root.dict->entries.end(),
                  [](const auto& kv) { return kv.second->kind == Kind::kTensor; });
  if (plain_dict || root.kind == Kind::kObject) {
    if (!choice.key.empty())
      throw ToolError(display_name + ": --key " + printable(choice.key) +
                      " names an entry of a "
                      "wrapper dict, but the file holds " +
                      (plain_dict ? "a plain state dict" : "a whole module") + "; leave --key out");
    entry = open_entry(root, display_name);
    if (!plain_dict)
      out.note =
          "read the " + entry.what + ": the keys of its state_dict(), and its module classes";
  } else if (root.is_dict()) {
    const std::vector<StateDictEntry> entries = find_state_dicts(root);
    const StateDictEntry& chosen = choose_entry(entries, root, choice, display_name);
    entry = open_entry(*chosen.value, display_name + ": '" + chosen.path + "'");
    out.entry = chosen.path;
    out.note = "took the " + entry.what + " under key '" + chosen.path + "' (" +
               (choice.key.empty() ? "the one with a policy layout" : "--key") +
               "); the rest of the file is ignored: " + describe_wrapper(root);
  } else {
    throw ToolError(display_name + ": data.pkl top level has type " + pickle_kind_name(root.kind) +
                    ", expected a state dict (a dict of tensors), a dict holding one, or a "
                    "whole module: save model.state_dict()");
  }
  // Views may repeat one stored element many times, so the elements about to be densified are
  // added up first: the file's size bounds nothing here.
  ElementBudget budget(display_name);
  for (const auto& [key, ref] : entry.tensors) {
    if (ref->size.size() > kMaxTensorRank)
      throw ToolError(display_name + ": tensor '" + printable(key) + "' has " +
                      std::to_string(ref->size.size()) + " dimensions; the limit is " +
                      std::to_string(kMaxTensorRank));
    const std::optional<int64_t> count = checked_element_count(ref->size);
    if (count)  // else build() refuses the tensor itself
      budget.add(*count * static_cast<int64_t>(element_parts(ref->storage->storage->type)));
  }
  TensorBuilder builder(zip);
  for (const auto& [key, ref] : entry.tensors) out.tensors.emplace(key, builder.build(key, *ref));
  out.modules = std::move(entry.modules);
  return out;
}

TensorMap read_torch_zip(const std::vector<uint8_t>& bytes, const std::string& display_name) {
  return read_torch_checkpoint(bytes, display_name).tensors;
}

}  // namespace flipnet::tools

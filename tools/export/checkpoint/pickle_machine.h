// A small restricted unpickler for torch.save's data.pkl. Hand-written: no C++ library reads
// pickles without executing them. It never calls or imports anything; the few callables a state
// dict needs (docs/checkpoint-formats.md section 4) are recognised by name and turned into inert
// values, a whole module's classes stay names with their instances' __dict__ beside them
// (pickle_globals.h), every other GLOBAL is refused. Input is untrusted: every read is
// bounds-checked and the value, stack, mark and memo counts are capped, so hostile bytes give a
// ToolError, never a crash or a hang.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tools/export/checkpoint/element_type.h"

namespace flipnet::tools {

struct PickleValue;

// A persistent id ('storage', torch.<Name>Storage, key, location, numel): names the zip record
// data/<key>; location ("cpu", "cuda:0") is kept for messages only.
struct StorageRef {
  ElementType type = ElementType::kFloat32;
  std::string class_name;  // "FloatStorage"
  std::string key;
  std::string location;
  int64_t numel = 0;  // elements of `type` in the storage
};

// torch._utils._rebuild_tensor_v2(storage, storage_offset, size, stride, requires_grad, hooks)
// with its argument types checked; offset and strides are in elements, not yet bounds-checked.
struct TensorRef {
  const PickleValue* storage = nullptr;  // kind kStorage
  int64_t storage_offset = 0;
  std::vector<int64_t> size;
  std::vector<int64_t> stride;
  size_t pickle_offset = 0;  // the REDUCE opcode, for messages
};

struct PickleValue {
  enum class Kind {
    kNone,
    kBool,
    kInt,
    kFloat,
    kString,
    kTuple,
    kList,
    kDict,
    kOrderedDict,
    kGlobal,   // a whitelisted callable or storage class, not yet called
    kStorage,  // from BINPERSID
    kTensor,   // from _rebuild_tensor_v2 (and _rebuild_parameter, unwrapped)
    kClass,    // a class name (GLOBAL of a module class); never called
    kObject,   // an instance of a kClass (NEWOBJ or copyreg._reconstructor), with its BUILD state
  };
  // A dict key as Python compares it (True == 1): the text is the key node's own, never copied,
  // so one long string keying thousands of dicts costs its bytes once.
  struct DictKey {
    char kind;                // 's' str, 'i' int or bool, 'n' None
    int64_t integer;          // 'i'
    const std::string* text;  // 's': the key node's text
    size_t hash;
    bool operator==(const DictKey& o) const {
      return kind == o.kind && integer == o.integer && (kind != 's' || *text == *o.text);
    }
  };
  struct DictKeyHash {
    size_t operator()(const DictKey& k) const { return k.hash; }
  };
  struct DictData {
    std::vector<std::pair<const PickleValue*, const PickleValue*>> entries;  // insertion order
    std::unordered_map<DictKey, size_t, DictKeyHash> index;  // key -> entries position
    const PickleValue* state = nullptr;  // BUILD argument (an OrderedDict's _metadata), or null
  };

  Kind kind = Kind::kNone;
  bool boolean = false;
  int64_t integer = 0;
  double real = 0.0;
  std::string text;      // kString; kGlobal, kClass: the name ("OrderedDict", "Linear", ...)
  size_t text_hash = 0;  // kString: the hash of text, taken once when read
  std::string module;  // kGlobal, kClass: "collections", "torch._utils", "torch.nn.modules.linear"
  std::vector<const PickleValue*> items;      // kTuple, kList
  std::unique_ptr<DictData> dict;             // kDict, kOrderedDict
  std::unique_ptr<StorageRef> storage;        // kStorage
  std::unique_ptr<TensorRef> tensor;          // kTensor
  const PickleValue* object_class = nullptr;  // kObject: its kClass
  const PickleValue* object_state = nullptr;  // kObject: the BUILD argument (its __dict__), or null

  bool is_dict() const { return kind == Kind::kDict || kind == Kind::kOrderedDict; }
};

// "dict", "OrderedDict", "tensor", ... for messages.
const char* pickle_kind_name(PickleValue::Kind kind);

// "torch.nn.modules.linear Linear" for a kClass, or a kObject's class; "" otherwise.
std::string pickle_class_name(const PickleValue& value);

// The unpickled value and the arena that owns every node (pickles may share and even cycle
// values, so nodes point at each other without owning).
class PickleTree {
 public:
  const PickleValue& root() const { return *root_; }

 private:
  friend class PickleMachine;
  std::vector<std::unique_ptr<PickleValue>> nodes_;
  const PickleValue* root_ = nullptr;
};

struct PickleLimits {
  size_t max_values = size_t{1} << 21;  // nodes in the arena
  size_t max_stack = size_t{1} << 20;   // values on the stack, and open MARKs
  size_t max_memo = size_t{1} << 20;    // memo entries
};

// Runs `data` up to STOP. `where` prefixes messages, e.g. "model.pt: data.pkl"; they continue
// with "offset 0x1a3: ...". Throws ToolError on anything outside the subset.
PickleTree unpickle(const uint8_t* data, size_t size, const std::string& where,
                    const PickleLimits& limits = PickleLimits());

}  // namespace flipnet::tools

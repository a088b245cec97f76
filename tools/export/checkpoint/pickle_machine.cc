#include "tools/export/checkpoint/pickle_machine.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "tools/common/printable_text.h"
#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/pickle_globals.h"
#include "tools/export/checkpoint/pickle_torch_args.h"

namespace flipnet::tools {
namespace {

using Kind = PickleValue::Kind;

std::string hex(uint64_t value) {
  static const char kDigits[] = "0123456789abcdef";
  std::string out;
  do {
    out.insert(out.begin(), kDigits[value & 0xf]);
    value >>= 4;
  } while (value != 0);
  return "0x" + out;
}

}  // namespace

const char* pickle_kind_name(Kind kind) {
  switch (kind) {
    case Kind::kNone:
      return "None";
    case Kind::kBool:
      return "bool";
    case Kind::kInt:
      return "int";
    case Kind::kFloat:
      return "float";
    case Kind::kString:
      return "str";
    case Kind::kTuple:
      return "tuple";
    case Kind::kList:
      return "list";
    case Kind::kDict:
      return "dict";
    case Kind::kOrderedDict:
      return "OrderedDict";
    case Kind::kGlobal:
      return "callable";
    case Kind::kStorage:
      return "storage";
    case Kind::kTensor:
      return "tensor";
    case Kind::kClass:
      return "class";
    case Kind::kObject:
      return "object";
  }
  return "?";
}

std::string pickle_class_name(const PickleValue& value) {
  if (value.kind == Kind::kClass) return value.module + " " + value.text;
  if (value.kind == Kind::kObject) return pickle_class_name(*value.object_class);
  return "";
}

class PickleMachine {
 public:
  PickleMachine(const uint8_t* data, size_t size, const std::string& where,
                const PickleLimits& limits)
      : data_(data), size_(size), where_(where), limits_(limits) {}

  PickleTree run();

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw ToolError(where_ + " offset " + hex(op_offset_) + ": " + message);
  }

  // --- input ---
  const uint8_t* take(size_t n, const char* what) {
    if (n > size_ - pos_) {
      fail(std::string("truncated: ") + what + " needs " + std::to_string(n) + " bytes, " +
           std::to_string(size_ - pos_) + " left");
    }
    const uint8_t* p = data_ + pos_;
    pos_ += n;
    return p;
  }
  uint64_t read_le(size_t n, const char* what) {
    const uint8_t* p = take(n, what);
    uint64_t v = 0;
    for (size_t i = 0; i < n; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
    return v;
  }
  std::string read_text(uint64_t length, const char* what) {
    if (length > size_ - pos_) {
      fail(std::string("truncated: ") + what + " of " + std::to_string(length) + " bytes, only " +
           std::to_string(size_ - pos_) + " left");
    }
    const uint8_t* p = take(static_cast<size_t>(length), what);
    if (!is_valid_utf8(p, static_cast<size_t>(length))) fail(std::string(what) + " is not UTF-8");
    return std::string(reinterpret_cast<const char*>(p), static_cast<size_t>(length));
  }
  // GLOBAL's "module\n" and "name\n".
  std::string read_line(const char* what) {
    const uint8_t* start = data_ + pos_;
    const void* newline = std::memchr(start, '\n', size_ - pos_);
    if (newline == nullptr) fail(std::string("truncated: ") + what + " has no newline");
    const size_t length = static_cast<size_t>(static_cast<const uint8_t*>(newline) - start);
    std::string line = read_text(length, what);
    ++pos_;
    return line;
  }

  // --- values ---
  PickleValue* make(Kind kind) {
    if (tree_.nodes_.size() >= limits_.max_values) {
      fail("more than " + std::to_string(limits_.max_values) + " values; not a state dict");
    }
    tree_.nodes_.push_back(std::make_unique<PickleValue>());
    PickleValue* value = tree_.nodes_.back().get();
    value->kind = kind;
    if (kind == Kind::kDict || kind == Kind::kOrderedDict) {
      value->dict = std::make_unique<PickleValue::DictData>();
    }
    return value;
  }
  PickleValue* make_int(int64_t v) {
    PickleValue* value = make(Kind::kInt);
    value->integer = v;
    return value;
  }

  // --- stack ---
  void push(PickleValue* value) {
    if (stack_.size() >= limits_.max_stack) {
      fail("pickle stack deeper than " + std::to_string(limits_.max_stack));
    }
    stack_.push_back(value);
  }
  size_t stack_floor() const { return marks_.empty() ? 0 : marks_.back(); }
  PickleValue* pop(const char* op) {
    if (stack_.size() <= stack_floor()) fail(std::string(op) + " on an empty stack");
    PickleValue* value = stack_.back();
    stack_.pop_back();
    return value;
  }
  PickleValue* top(const char* op) {
    if (stack_.size() <= stack_floor()) fail(std::string(op) + " on an empty stack");
    return stack_.back();
  }
  std::vector<PickleValue*> pop_to_mark(const char* op) {
    if (marks_.empty()) fail(std::string(op) + " without a MARK");
    const size_t mark = marks_.back();
    marks_.pop_back();
    std::vector<PickleValue*> items(stack_.begin() + static_cast<std::ptrdiff_t>(mark),
                                    stack_.end());
    stack_.resize(mark);
    return items;
  }
  PickleValue* make_tuple(std::vector<PickleValue*> items) {
    PickleValue* tuple = make(Kind::kTuple);
    tuple->items.assign(items.begin(), items.end());
    return tuple;
  }

  // --- memo ---
  void memo_put(uint64_t index, PickleValue* value) {
    if (memo_.size() >= limits_.max_memo && memo_.count(index) == 0) {
      fail("memo larger than " + std::to_string(limits_.max_memo) + " entries");
    }
    memo_[index] = value;
  }
  PickleValue* memo_get(uint64_t index) {
    const auto it = memo_.find(index);
    if (it == memo_.end()) fail("memo entry " + std::to_string(index) + " was never stored");
    return it->second;
  }

  void op_global(const std::string& module, const std::string& name);
  void op_reduce(const char* op);
  void op_build();
  void op_int();
  PickleValue* make_object(const PickleValue* cls);
  void op_persistent_id();
  void set_item(PickleValue* dict, PickleValue* key, PickleValue* value);
  PickleValue* rebuild_tensor(const PickleValue& args);
  PickleValue::DictKey dict_key(const PickleValue& key);
  void push_string(uint64_t length, const char* what);

  const uint8_t* data_;
  size_t size_;
  std::string where_;
  PickleLimits limits_;
  size_t pos_ = 0;
  size_t op_offset_ = 0;
  PickleTree tree_;
  std::vector<PickleValue*> stack_;
  std::vector<size_t> marks_;
  std::unordered_map<uint64_t, PickleValue*> memo_;
  size_t copied_items_ = 0;
};

void PickleMachine::op_global(const std::string& module, const std::string& name) {
  const std::optional<PickleGlobal> what = classify_pickle_global(module, name);
  if (!what) fail(refused_global_message(module, name));
  PickleValue* global = make(*what == PickleGlobal::kClass ? Kind::kClass : Kind::kGlobal);
  global->module = module;
  global->text = name;
  global->integer = static_cast<int64_t>(*what);
  push(global);
}

PickleValue::DictKey PickleMachine::dict_key(const PickleValue& key) {
  switch (key.kind) {
    case Kind::kString:
      return {'s', 0, &key.text, key.text_hash};
    case Kind::kInt:
      return {'i', key.integer, nullptr, std::hash<int64_t>()(key.integer)};
    case Kind::kBool:  // Python: True == 1
      return {'i', key.boolean ? 1 : 0, nullptr, std::hash<int64_t>()(key.boolean ? 1 : 0)};
    case Kind::kNone:
      return {'n', 0, nullptr, 0};
    default:
      fail(std::string("dict key of type ") + pickle_kind_name(key.kind) + " is not supported");
  }
}

void PickleMachine::push_string(uint64_t length, const char* what) {
  PickleValue* s = make(Kind::kString);
  s->text = read_text(length, what);
  s->text_hash = std::hash<std::string>()(s->text);
  push(s);
}

void PickleMachine::set_item(PickleValue* dict, PickleValue* key, PickleValue* value) {
  if (!dict->is_dict()) {
    fail(std::string("SETITEM on a ") + pickle_kind_name(dict->kind) + ", not a dict");
  }
  auto& data = *dict->dict;
  const auto [it, inserted] = data.index.emplace(dict_key(*key), data.entries.size());
  if (inserted) {
    data.entries.emplace_back(key, value);
  } else {
    data.entries[it->second].second = value;  // as Python: a repeated key keeps the last value
  }
}

PickleValue* PickleMachine::rebuild_tensor(const PickleValue& args) {
  auto tensor = std::make_unique<TensorRef>();
  const std::string error = read_tensor_args(args, tensor.get());
  if (!error.empty()) fail(error);
  tensor->pickle_offset = op_offset_;
  PickleValue* value = make(Kind::kTensor);
  value->tensor = std::move(tensor);
  return value;
}

PickleValue* PickleMachine::make_object(const PickleValue* cls) {
  PickleValue* object = make(Kind::kObject);
  object->object_class = cls;
  return object;
}

void PickleMachine::op_reduce(const char* op) {
  PickleValue* args = pop(op);
  PickleValue* callable = pop(op);
  if (args->kind != Kind::kTuple) fail(std::string(op) + " arguments are not a tuple");
  if (callable->kind == Kind::kClass) {
    // NEWOBJ is cls.__new__(cls): an empty instance, filled by BUILD. Calling a class would run
    // its __init__ (or a factory under a class-like name): refused.
    if (std::string(op) == "NEWOBJ" && args->items.empty()) return push(make_object(callable));
    fail(std::string(op) + " calls class '" + printable(pickle_class_name(*callable)) +
         "' with arguments; only objects built by NEWOBJ and BUILD (torch.nn.Module) are read");
  }
  if (callable->kind != Kind::kGlobal) {
    fail(std::string(op) + " calls a " + pickle_kind_name(callable->kind) + ", not a callable");
  }
  const std::string& name = callable->text;
  switch (static_cast<PickleGlobal>(callable->integer)) {
    case PickleGlobal::kOrderedDict:
      if (!args->items.empty()) fail("OrderedDict() with arguments is not supported");
      return push(make(Kind::kOrderedDict));
    case PickleGlobal::kRebuildTensor:
      return push(rebuild_tensor(*args));
    case PickleGlobal::kSet: {  // set() or set([items]): kept as a list
      PickleValue* list = make(Kind::kList);
      if (args->items.size() > 1 ||
          (args->items.size() == 1 && args->items[0]->kind != Kind::kList))
        fail("set() takes one list here");
      if (!args->items.empty()) {
        // The copy is not paid for by pickle bytes (one list may be memoized and passed to set()
        // again and again), so it counts against the value limit.
        copied_items_ += args->items[0]->items.size();
        if (copied_items_ > limits_.max_values)
          fail("set() copies more than " + std::to_string(limits_.max_values) +
               " items in all; the limit is " + std::to_string(limits_.max_values));
        list->items = args->items[0]->items;
      }
      return push(list);
    }
    case PickleGlobal::kReconstructor:  // copyreg._reconstructor(cls, object, None)
      if (args->items.size() != 3 || args->items[0]->kind != Kind::kClass ||
          args->items[1]->kind != Kind::kGlobal ||
          static_cast<PickleGlobal>(args->items[1]->integer) != PickleGlobal::kObjectBase ||
          args->items[2]->kind != Kind::kNone)
        fail("copyreg _reconstructor is read only as (class, object, None)");
      return push(make_object(args->items[0]));
    case PickleGlobal::kRebuildParameter:
    case PickleGlobal::kRebuildParameterState: {
      // A Parameter is its tensor here; requires_grad and hooks do not matter for export.
      const size_t expected = name == "_rebuild_parameter" ? 3 : 4;
      if (args->items.size() != expected) {
        fail(name + " takes " + std::to_string(expected) + " arguments, got " +
             std::to_string(args->items.size()));
      }
      // Tensors are never mutated (BUILD/SETITEM/APPEND refuse them), so sharing the node is safe.
      PickleValue* tensor = const_cast<PickleValue*>(args->items[0]);
      if (tensor->kind != Kind::kTensor)
        fail(name + " wraps a " + std::string(pickle_kind_name(tensor->kind)) + ", not a tensor");
      if (expected == 4) {
        const PickleValue& state = *args->items[3];
        const bool empty =
            state.kind == Kind::kNone || (state.is_dict() && state.dict->entries.empty());
        if (!empty) fail("_rebuild_parameter_with_state with Python attributes is not supported");
      }
      return push(tensor);
    }
    case PickleGlobal::kObjectBase:
      fail("builtins object may only appear inside copyreg _reconstructor");
    case PickleGlobal::kStorageClass:
    case PickleGlobal::kClass:
      break;
  }
  fail("torch " + printable(name) + " may only appear inside a storage persistent id");
}

void PickleMachine::op_build() {
  PickleValue* state = pop("BUILD");
  PickleValue* target = top("BUILD");
  if (target->kind == Kind::kObject) {
    if (target->object_state != nullptr)
      fail("BUILD twice on one '" + printable(pickle_class_name(*target)) + "' object");
    if (!state->is_dict())
      fail("BUILD of a '" + printable(pickle_class_name(*target)) + "' object with a " +
           pickle_kind_name(state->kind) + " state is not supported (expected its __dict__)");
    target->object_state = state;
    return;
  }
  if (!target->is_dict()) {
    fail(std::string("BUILD on a ") + pickle_kind_name(target->kind) + " is not supported");
  }
  target->dict->state = state;  // an OrderedDict's _metadata: kept and ignored
}

// INT (protocol 0/1): a decimal line; "01" and "00" are True and False.
void PickleMachine::op_int() {
  const std::string line = read_line("INT");
  if (line == "01" || line == "00") {
    PickleValue* b = make(Kind::kBool);
    b->boolean = line == "01";
    return push(b);
  }
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(line.c_str(), &end, 10);
  if (line.empty() || *end != '\0' || errno == ERANGE)
    fail("INT '" + printable(line) + "' is not an int64");
  push(make_int(v));
}

void PickleMachine::op_persistent_id() {
  const PickleValue* pid = pop("BINPERSID");
  auto storage = std::make_unique<StorageRef>();
  const std::string error = read_storage_id(*pid, storage.get());
  if (!error.empty()) fail(error);
  PickleValue* value = make(Kind::kStorage);
  value->storage = std::move(storage);
  push(value);
}

PickleTree PickleMachine::run() {
  while (pos_ < size_) {
    op_offset_ = pos_;
    const uint8_t op = data_[pos_++];
    switch (op) {
      case 0x80: {  // PROTO
        const uint64_t protocol = read_le(1, "PROTO");
        if (protocol < 2 || protocol > 5) {
          fail("pickle protocol " + std::to_string(protocol) +
               " is not supported (torch.save writes 2; 4 and 5 are read too)");
        }
        break;
      }
      case 0x95: {  // FRAME: a length hint, the opcodes follow inline
        const uint64_t length = read_le(8, "FRAME");
        if (length > size_ - pos_)
          fail("FRAME of " + std::to_string(length) + " bytes is truncated");
        break;
      }
      case 'c': {  // GLOBAL
        const std::string module = read_line("GLOBAL module");
        const std::string name = read_line("GLOBAL name");
        op_global(module, name);
        break;
      }
      case 0x93: {  // STACK_GLOBAL
        const PickleValue* name = pop("STACK_GLOBAL");
        const PickleValue* module = pop("STACK_GLOBAL");
        if (name->kind != Kind::kString || module->kind != Kind::kString) {
          fail("STACK_GLOBAL needs two str");
        }
        op_global(module->text, name->text);
        break;
      }
      case 'q':
        memo_put(read_le(1, "BINPUT"), top("BINPUT"));
        break;
      case 'r':
        memo_put(read_le(4, "LONG_BINPUT"), top("LONG_BINPUT"));
        break;
      case 0x94:
        memo_put(memo_.size(), top("MEMOIZE"));
        break;
      case 'h':
        push(memo_get(read_le(1, "BINGET")));
        break;
      case 'j':
        push(memo_get(read_le(4, "LONG_BINGET")));
        break;
      case '(':  // MARK
        if (marks_.size() >= limits_.max_stack) fail("too many nested MARKs");
        marks_.push_back(stack_.size());
        break;
      case ')':
        push(make(Kind::kTuple));
        break;
      case '}':
        push(make(Kind::kDict));
        break;
      case ']':
      case 0x8f:  // EMPTY_SET (protocol 4): a set is kept as a list
        push(make(Kind::kList));
        break;
      case 't':
        push(make_tuple(pop_to_mark("TUPLE")));
        break;
      case 0x85:
      case 0x86:
      case 0x87: {  // TUPLE1..3
        const size_t n = static_cast<size_t>(op - 0x84);
        std::vector<PickleValue*> items(n);
        for (size_t i = n; i-- > 0;) items[i] = pop("TUPLEn");
        push(make_tuple(std::move(items)));
        break;
      }
      case 'X': {  // BINUNICODE
        push_string(read_le(4, "BINUNICODE length"), "BINUNICODE");
        break;
      }
      case 0x8c: {  // SHORT_BINUNICODE
        push_string(read_le(1, "SHORT_BINUNICODE length"), "SHORT_BINUNICODE");
        break;
      }
      case 0x8d: {  // BINUNICODE8
        push_string(read_le(8, "BINUNICODE8 length"), "BINUNICODE8");
        break;
      }
      case 'U': {  // SHORT_BINSTRING (torch.load decodes it as UTF-8)
        push_string(read_le(1, "SHORT_BINSTRING length"), "SHORT_BINSTRING");
        break;
      }
      case 'K':
        push(make_int(static_cast<int64_t>(read_le(1, "BININT1"))));
        break;
      case 'M':
        push(make_int(static_cast<int64_t>(read_le(2, "BININT2"))));
        break;
      case 'J':
        push(make_int(static_cast<int32_t>(static_cast<uint32_t>(read_le(4, "BININT")))));
        break;
      case 0x8a: {  // LONG1: little-endian two's complement, up to 8 bytes here
        const uint64_t n = read_le(1, "LONG1 length");
        if (n > 8) fail("LONG1 integer of " + std::to_string(n) + " bytes does not fit int64");
        uint64_t v = read_le(static_cast<size_t>(n), "LONG1");
        if (n > 0 && n < 8 && (v >> (8 * n - 1)) != 0) v |= ~uint64_t{0} << (8 * n);
        push(make_int(static_cast<int64_t>(v)));
        break;
      }
      case 'G': {  // BINFLOAT, big-endian
        const uint8_t* p = take(8, "BINFLOAT");
        uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) bits = (bits << 8) | p[i];
        PickleValue* f = make(Kind::kFloat);
        std::memcpy(&f->real, &bits, sizeof bits);
        push(f);
        break;
      }
      case 0x88:
      case 0x89: {  // NEWTRUE, NEWFALSE
        PickleValue* b = make(Kind::kBool);
        b->boolean = op == 0x88;
        push(b);
        break;
      }
      case 'N':
        push(make(Kind::kNone));
        break;
      case 'Q':
        op_persistent_id();
        break;
      case 'R':
        op_reduce("REDUCE");
        break;
      case 0x81:
        op_reduce("NEWOBJ");
        break;
      case 'b':
        op_build();
        break;
      case 'I':
        op_int();
        break;
      case 's': {  // SETITEM
        PickleValue* value = pop("SETITEM");
        PickleValue* key = pop("SETITEM");
        set_item(top("SETITEM"), key, value);
        break;
      }
      case 'u': {  // SETITEMS
        const std::vector<PickleValue*> items = pop_to_mark("SETITEMS");
        if (items.size() % 2 != 0) fail("SETITEMS with an odd number of values");
        PickleValue* dict = top("SETITEMS");
        for (size_t i = 0; i < items.size(); i += 2) set_item(dict, items[i], items[i + 1]);
        break;
      }
      case 'a': {  // APPEND
        PickleValue* value = pop("APPEND");
        PickleValue* list = top("APPEND");
        if (list->kind != Kind::kList) fail("APPEND to a non-list");
        list->items.push_back(value);
        break;
      }
      case 0x90:   // ADDITEMS (to a set)
      case 'e': {  // APPENDS
        const std::vector<PickleValue*> items = pop_to_mark("APPENDS");
        PickleValue* list = top("APPENDS");
        if (list->kind != Kind::kList) fail("APPENDS to a non-list");
        list->items.insert(list->items.end(), items.begin(), items.end());
        break;
      }
      case '.': {  // STOP
        tree_.root_ = pop("STOP");
        return std::move(tree_);
      }
      default: {
        std::string shown;
        if (op >= 0x21 && op < 0x7f) shown = std::string(" ('") + static_cast<char>(op) + "')";
        fail("pickle opcode " + hex(op) + shown + " is not supported in a state dict");
      }
    }
  }
  op_offset_ = pos_;
  fail("pickle ends without STOP");
}

PickleTree unpickle(const uint8_t* data, size_t size, const std::string& where,
                    const PickleLimits& limits) {
  return PickleMachine(data, size, where, limits).run();
}

}  // namespace flipnet::tools

// The unpickler never executes anything: a GLOBAL outside the whitelist is refused by module and
// name, at its offset, before any REDUCE could call it; through GLOBAL and STACK_GLOBAL alike.
#include <catch2/catch.hpp>
#include <string>

using namespace std::string_literals;

#include "tests/checkpoint/test_support.h"
#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/checkpoint_reader.h"
#include "tools/export/checkpoint/pickle_machine.h"

namespace flipnet::tools {
namespace {

using Catch::Contains;

PickleTree run(const std::string& bytes) {
  return unpickle(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), "t.pkl");
}

TEST_CASE("hostile zip: GLOBAL posix system is refused with its name and offset") {
  CHECK_THROWS_WITH(read_checkpoint(testing::fixture("hostile_posix_system.pt")),
                    Contains("hostile_posix_system.pt: data.pkl offset 0x2: pickle GLOBAL "
                             "'posix system' is not allowed (allowed: collections OrderedDict"));
}

TEST_CASE("hostile zip: STACK_GLOBAL builtins eval (protocol 4) is refused") {
  CHECK_THROWS_WITH(read_checkpoint(testing::fixture("hostile_stack_global.pt")),
                    Contains("pickle GLOBAL 'builtins eval' is not allowed"));
}

TEST_CASE("pickle: other dangerous or foreign globals are refused") {
  CHECK_THROWS_WITH(
      run("\x80\x02"
          "c__builtin__\ngetattr\n."),
      Contains("t.pkl offset 0x2: pickle GLOBAL '__builtin__ getattr' is not allowed"));
  CHECK_THROWS_WITH(run("\x80\x02"
                        "csubprocess\nPopen\n."),
                    Contains("'subprocess Popen'"));
  CHECK_THROWS_WITH(run("\x80\x02"
                        "cnumpy.core.multiarray\n_reconstruct\n."),
                    Contains("numpy arrays are not supported"));
  CHECK_THROWS_WITH(run("\x80\x02"
                        "ctorch._utils\n_rebuild_qtensor\n."),
                    Contains("quantized tensors are not supported"));
  CHECK_THROWS_WITH(run("\x80\x02"
                        "ctorch\nload\n."),
                    Contains("'torch load' is not allowed"));
  // Control bytes in a name are shown escaped, never raw.
  CHECK_THROWS_WITH(run("\x80\x02"
                        "cos\x01\nsystem\n."),
                    Contains("'os\\x01 system'"));
}

TEST_CASE("pickle: whitelisted callables cannot be misused") {
  // A storage class may only appear inside a persistent id, never be called.
  CHECK_THROWS_WITH(run("\x80\x02"
                        "ctorch\nFloatStorage\n)R."),
                    Contains("may only appear inside a storage persistent id"));
  // OrderedDict with arguments would need evaluation of the pairs.
  CHECK_THROWS_WITH(run("\x80\x02"
                        "ccollections\nOrderedDict\n(]t"
                        "R."),
                    Contains("OrderedDict() with arguments is not supported"));
  // REDUCE of something that is not a callable.
  CHECK_THROWS_WITH(run("\x80\x02"
                        "N)R."s),
                    Contains("REDUCE calls a None, not a callable"));
  // _rebuild_tensor_v2 with a non-storage first argument.
  CHECK_THROWS_WITH(run("\x80\x02"
                        "ctorch._utils\n_rebuild_tensor_v2\n(NK\x00))\x89}tR."s),
                    Contains("argument 1 is a None, not a storage"));
}

TEST_CASE("pickle: module classes stay names, they are never called") {
  // NEWOBJ of a class with no arguments, then BUILD with its __dict__: an inert object.
  const PickleTree tree =
      run("\x80\x02"
          "c__main__\nActor\n)\x81}X\x01\x00\x00\x00"
          "pK\x02sb."s);
  REQUIRE(tree.root().kind == PickleValue::Kind::kObject);
  CHECK(pickle_class_name(tree.root()) == "__main__ Actor");
  REQUIRE(tree.root().object_state != nullptr);
  CHECK(tree.root().object_state->dict->entries.size() == 1);
  // Protocol 0/1: copyreg._reconstructor(cls, object, None), INT for bools and ints.
  const PickleTree old =
      run("ccopy_reg\n_reconstructor\n(ctorch.nn.modules.linear\nLinear\nc__builtin__\nobject\nNtR"
          "}(X\x01\x00\x00\x00"
          "aI01\nX\x01\x00\x00\x00"
          "bI-7\nub."s);
  REQUIRE(old.root().kind == PickleValue::Kind::kObject);
  CHECK(pickle_class_name(old.root()) == "torch.nn.modules.linear Linear");
  const auto& entries = old.root().object_state->dict->entries;
  REQUIRE(entries.size() == 2);
  CHECK(entries[0].second->kind == PickleValue::Kind::kBool);
  CHECK(entries[0].second->boolean);
  CHECK(entries[1].second->integer == -7);
  // set([...]) and EMPTY_SET/ADDITEMS become lists.
  CHECK(run("\x80\x02"
            "c__builtin__\nset\n]X\x01\x00\x00\x00"
            "xa\x85R."s)
            .root()
            .items.size() == 1);
  CHECK(run("\x80\x04\x8f(K\x01K\x02\x90."s).root().items.size() == 2);

  // Calling a class would run its code: refused, naming it.
  CHECK_THROWS_WITH(run("\x80\x02"
                        "c__main__\nActor\n(K\x01tR."s),
                    Contains("REDUCE calls class '__main__ Actor' with arguments"));
  CHECK_THROWS_WITH(run("\x80\x02"
                        "c__main__\nActor\n)R."s),
                    Contains("REDUCE calls class '__main__ Actor'"));
  CHECK_THROWS_WITH(run("\x80\x02"
                        "c__main__\nActor\n)\x81K\x01"
                        "b."s),
                    Contains("BUILD of a '__main__ Actor' object with a int state"));
  CHECK_THROWS_WITH(run("\x80\x02"
                        "c__main__\nActor\n)\x81}b}b."s),
                    Contains("BUILD twice"));
  // The helpers of whole modules cannot be misused either.
  CHECK_THROWS_WITH(run("\x80\x02"
                        "cbuiltins\nobject\n)R."s),
                    Contains("builtins object may only appear inside copyreg _reconstructor"));
  CHECK_THROWS_WITH(run("\x80\x02"
                        "ccopyreg\n_reconstructor\n(K\x01K\x02NtR."s),
                    Contains("copyreg _reconstructor is read only as (class, object, None)"));
  CHECK_THROWS_WITH(run("\x80\x02"
                        "cbuiltins\nset\n(K\x01tR."s),
                    Contains("set() takes one list here"));
  // Class-like names from the standard library, numpy and torch proper are not module classes.
  for (const char* name :
       {"cos\nPathLike\n.", "csubprocess\nPopen\n.", "cbuiltins\nException\n.", "ctorch\nTensor\n.",
        "ctorch.optim.adam\nAdam\n.", "ccollections\nChainMap\n.", "cnumpy\nDtype\n."}) {
    INFO(name);
    CHECK_THROWS_WITH(run("\x80\x02"s + name), Contains("is not allowed"));
  }
  CHECK_THROWS_WITH(run("\x80\x02"
                        "ctorch.optim.adam\nAdam\n."s),
                    Contains("an optimizer object (not its state_dict()) cannot be read"));
}

TEST_CASE("pickle: the whitelist builds the expected values") {
  // OrderedDict(); BINPERSID storage; _rebuild_tensor_v2; _rebuild_parameter; SETITEMS; BUILD.
  const std::string pid =
      "(X\x07\x00\x00\x00storage"
      "ctorch\nLongStorage\n"
      "X\x01\x00\x00\x00"
      "0"
      "X\x03\x00\x00\x00"
      "cpu"
      "K\x04"
      "tQ"s;
  const std::string tensor =
      "ctorch._utils\n_rebuild_tensor_v2\n(" + pid + "K\x01K\x03\x85K\x01\x85\x89}tR"s;
  const std::string param = "ctorch._utils\n_rebuild_parameter\n(" + tensor + "\x88}tR"s;
  const std::string pickle =
      "\x80\x02"
      "ccollections\nOrderedDict\n)R(X\x01\x00\x00\x00w"s +
      param + "u}X\x09\x00\x00\x00_metadata}sb."s;
  const PickleTree tree = run(pickle);
  const PickleValue& root = tree.root();
  REQUIRE(root.kind == PickleValue::Kind::kOrderedDict);
  REQUIRE(root.dict->entries.size() == 1);
  CHECK(root.dict->entries[0].first->text == "w");
  const PickleValue& value = *root.dict->entries[0].second;
  REQUIRE(value.kind == PickleValue::Kind::kTensor);
  CHECK(value.tensor->storage_offset == 1);
  CHECK(value.tensor->size == std::vector<int64_t>{3});
  CHECK(value.tensor->stride == std::vector<int64_t>{1});
  CHECK(value.tensor->storage->storage->type == ElementType::kInt64);
  CHECK(value.tensor->storage->storage->numel == 4);
  CHECK(root.dict->state != nullptr);
}

}  // namespace
}  // namespace flipnet::tools

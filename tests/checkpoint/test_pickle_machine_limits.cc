// The unpickler's defences against malformed input: truncation, stack and memo misuse, unknown
// opcodes, oversized integers, invalid UTF-8, and caps on values, stack depth and memo size.
#include <catch2/catch.hpp>
#include <string>

#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/pickle_machine.h"

using namespace std::string_literals;

namespace flipnet::tools {
namespace {

using Catch::Contains;
using Kind = PickleValue::Kind;

PickleTree run(const std::string& bytes, const PickleLimits& limits = PickleLimits()) {
  return unpickle(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), "t.pkl", limits);
}

TEST_CASE("pickle: scalars decode like Python") {
  CHECK(run("\x80\x02J\xfe\xff\xff\xff."s).root().integer == -2);
  CHECK(run("\x80\x02M\x34\x12."s).root().integer == 0x1234);
  CHECK(run("\x80\x02\x8a\x02\x00\x80."s).root().integer == -32768);  // LONG1 sign extends
  CHECK(run("\x80\x02\x8a\x08\xff\xff\xff\xff\xff\xff\xff\x7f."s).root().integer == INT64_MAX);
  CHECK(run("\x80\x02\x8a\x00."s).root().integer == 0);
  CHECK(run("\x80\x02G\x3f\xf8\x00\x00\x00\x00\x00\x00."s).root().real == 1.5);  // big-endian
  CHECK(run("\x80\x02\x88."s).root().boolean);
  CHECK(run("\x80\x04\x8c\x03"
            "abc."s)
            .root()
            .text == "abc");
  CHECK(run("\x80\x04\x8d\x02\x00\x00\x00\x00\x00\x00\x00hi."s).root().text == "hi");
  CHECK(run("\x80\x02U\x02ok."s).root().text == "ok");
}

TEST_CASE("pickle: memo, marks and containers") {
  // MEMOIZE/BINGET share one list; APPENDS fills it; TUPLE collects from MARK.
  const PickleTree tree =
      run("\x80\x04]\x94(K\x01K\x02"
          "eh\x00\x86."s);
  const PickleValue& pair = tree.root();
  REQUIRE(pair.kind == Kind::kTuple);
  REQUIRE(pair.items.size() == 2);
  CHECK(pair.items[0] == pair.items[1]);
  CHECK(pair.items[0]->items.size() == 2);
  // A repeated dict key keeps the last value, as Python does.
  const PickleTree dict = run("\x80\x02}(K\x01K\x02K\x01K\x03u."s);
  REQUIRE(dict.root().dict->entries.size() == 1);
  CHECK(dict.root().dict->entries[0].second->integer == 3);
  // Keys compare as Python's do: True == 1, "1" != 1, two str nodes of one text are one key.
  const PickleTree key_tree =
      run("\x80\x02}(K\x01K\x02\x88K\x03\x8c\x01"
          "1K\x04\x8c\x02"
          "abK\x05\x8c\x02"
          "abK\x06NK\x07NK\x08u."s);
  const PickleValue& keys = key_tree.root();
  REQUIRE(keys.dict->entries.size() == 4);
  CHECK(keys.dict->entries[0].second->integer == 3);
  CHECK(keys.dict->entries[1].first->text == "1");
  CHECK(keys.dict->entries[2].second->integer == 6);
  CHECK(keys.dict->entries[3].second->integer == 8);
  // A list that contains itself is harmless: nodes are owned by the arena, not by each other.
  const PickleTree cycle =
      run("\x80\x02]q\x00h\x00"
          "a."s);
  CHECK(cycle.root().items.at(0) == &cycle.root());
}

TEST_CASE("pickle: malformed input gives a ToolError with the offset") {
  CHECK_THROWS_WITH(run("\x80\x02X\xff\x00\x00\x00"
                        "abc"s),
                    Contains("t.pkl offset 0x2: truncated: BINUNICODE of 255 bytes, only 3 left"));
  CHECK_THROWS_WITH(run("\x80\x02"
                        "ccollections"s),
                    Contains("GLOBAL module has no newline"));
  CHECK_THROWS_WITH(run("\x80\x02J\x01\x00"s), Contains("truncated: BININT needs 4 bytes"));
  CHECK_THROWS_WITH(run("\x80\x02h\x05."s), Contains("offset 0x2: memo entry 5 was never stored"));
  CHECK_THROWS_WITH(run("\x80\x02."s), Contains("STOP on an empty stack"));
  // Values below the last MARK are out of reach, as in Python.
  CHECK_THROWS_WITH(run("\x80\x02}K\x01(K\x02s."s), Contains("SETITEM on an empty stack"));
  CHECK_THROWS_WITH(run("\x80\x02}(K\x01u."s), Contains("SETITEMS with an odd number of values"));
  CHECK_THROWS_WITH(run("\x80\x02t."s), Contains("TUPLE without a MARK"));
  CHECK_THROWS_WITH(run("\x80\x02K\x01K\x02"
                        "a."s),
                    Contains("APPEND to a non-list"));
  CHECK_THROWS_WITH(run("\x80\x02K\x01K\x02"
                        "b."s),
                    Contains("BUILD on a int is not supported"));
  CHECK_THROWS_WITH(run("\x80\x02}]K\x01s."s), Contains("dict key of type list is not supported"));
  CHECK_THROWS_WITH(run("\x80\x02\x8a\x0a"
                        "0123456789."s),
                    Contains("LONG1 integer of 10 bytes does not fit int64"));
  CHECK_THROWS_WITH(run("\x80\x01N."s), Contains("pickle protocol 1 is not supported"));
  CHECK_THROWS_WITH(run("\x80\x06N."s), Contains("pickle protocol 6 is not supported"));
  CHECK_THROWS_WITH(run("\x80\x02"
                        "F1.5\n."s),
                    Contains("offset 0x2: pickle opcode 0x46 ('F') is not supported"));
  CHECK_THROWS_WITH(run("I1x\n."s), Contains("offset 0x0: INT '1x' is not an int64"));
  CHECK_THROWS_WITH(run("I99999999999999999999\n."s), Contains("is not an int64"));
  CHECK_THROWS_WITH(run("I12"s), Contains("INT has no newline"));
  CHECK_THROWS_WITH(run("\x80\x02N"s), Contains("offset 0x3: pickle ends without STOP"));
  CHECK_THROWS_WITH(run("\x80\x02\x8c\x02\xc3\x28."s), Contains("SHORT_BINUNICODE is not UTF-8"));
  CHECK_THROWS_WITH(run("\x80\x04\x95\xff\x00\x00\x00\x00\x00\x00\x00N."s),
                    Contains("FRAME of 255 bytes is truncated"));
  CHECK_THROWS_WITH(run(""), Contains("pickle ends without STOP"));
}

TEST_CASE("pickle: value, stack, mark and memo counts are capped") {
  PickleLimits limits;
  limits.max_values = 8;
  CHECK_THROWS_WITH(run("\x80\x02" + std::string(9, 'N') + "."s, limits),
                    Contains("more than 8 values"));
  limits = PickleLimits();
  limits.max_stack = 4;
  CHECK_THROWS_WITH(run("\x80\x02]h\x00"s, limits), Contains("memo entry 0"));  // sanity
  CHECK_THROWS_WITH(run("\x80\x02]q\x00h\x00h\x00h\x00h\x00."s, limits),
                    Contains("pickle stack deeper than 4"));
  CHECK_THROWS_WITH(run("\x80\x02(((((."s, limits), Contains("too many nested MARKs"));
  limits = PickleLimits();
  limits.max_memo = 2;
  CHECK_THROWS_WITH(run("\x80\x02Nq\x00q\x01q\x02."s, limits),
                    Contains("memo larger than 2 entries"));
  // Re-storing an existing index does not grow the memo.
  CHECK_NOTHROW(run("\x80\x02Nq\x00q\x01q\x01q\x00."s, limits));
}

}  // namespace
}  // namespace flipnet::tools

// A damaged DBC (cut short, a byte changed) gives a database or a ToolError "FILE:LINE: ...",
// never a crash, a hang or another exception: the reader faces files copied off ECU tools and
// mail attachments. Run under ASan/UBSan by scripts/test.sh.
#include <catch2/catch.hpp>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "tests/dbc/dbc_test_support.h"
#include "tools/common/tool_error.h"
#include "tools/dbc/dbc_reader.h"

namespace flipnet::tools::testing {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// True if parsed, false if refused with a FILE:LINE message; anything else fails the test.
bool parses(const std::string& text) {
  try {
    parse_dbc(text, kTestFile);
    return true;
  } catch (const ToolError& e) {
    CHECK(std::string(e.what()).rfind("test.dbc:", 0) == 0);
    return false;
  }
}

}  // namespace

TEST_CASE("damage: truncations and changed bytes of a production file never crash") {
  // mazda_2017.dbc: both byte orders, value tables, comments, a missing ';' at its end.
  const std::string original = read_text(production_dbc("mazda_2017.dbc"));
  REQUIRE(parses(original));
  std::mt19937 random(20250101);
  size_t refused = 0;
  for (int i = 0; i < 200; ++i) {
    const size_t cut = std::uniform_int_distribution<size_t>(0, original.size())(random);
    refused += parses(original.substr(0, cut)) ? 0 : 1;
  }
  const char kReplacements[] = {'\0', '"',  ';',  ':',    '|', '@', '-', '9',
                                'x',  '\n', '\r', '\xFF', '(', ']', ','};
  for (int i = 0; i < 800; ++i) {
    std::string damaged = original;
    const size_t at = std::uniform_int_distribution<size_t>(0, original.size() - 1)(random);
    damaged[at] =
        kReplacements[std::uniform_int_distribution<size_t>(0, sizeof kReplacements - 1)(random)];
    refused += parses(damaged) ? 0 : 1;
  }
  CHECK(refused > 0);  // the damage was noticed, not always ignored
}

}  // namespace flipnet::tools::testing

// Fuzz target: DBC text -> DbcDatabase -> the listing flipnet-dbc prints (which walks every
// message, signal, value table and attribute the reader kept).
#include <cstddef>
#include <cstdint>
#include <string>

#include "tests/fuzz/tool_input.h"
#include "tools/dbc/dbc_listing.h"
#include "tools/dbc/dbc_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  flipnet::testing::expect_tool_error_or_success([&] {
    const flipnet::tools::DbcDatabase db = flipnet::tools::parse_dbc(text, "fuzz.dbc");
    (void)flipnet::tools::format_dbc_listing(db);
  });
  return 0;
}

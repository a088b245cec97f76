// Fuzz target: the pickle machine alone, on data.pkl streams (seeds are the data.pkl files of the
// checkpoint fixtures). Limits are the reader's defaults, which the exporter uses.
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/tool_input.h"
#include "tools/export/checkpoint/pickle_machine.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  flipnet::testing::expect_tool_error_or_success([&] {
    const flipnet::tools::PickleTree tree = flipnet::tools::unpickle(data, size, "fuzz.pkl");
    FLIPNET_FUZZ_REQUIRE(flipnet::tools::pickle_kind_name(tree.root().kind) != nullptr);
  });
  return 0;
}

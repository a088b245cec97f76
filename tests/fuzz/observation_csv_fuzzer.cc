// Fuzz target: an observation CSV as flipnet-replay and flipnet-latency read it, with the row
// width (which the model gives those tools) taken from the first line's fields, 1-64. Every row
// read must hold exactly that many finite values.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "tests/fuzz/tool_input.h"
#include "tools/common/observation_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t first_line = std::min(text.find('\n'), text.size());
  const auto commas = static_cast<size_t>(std::count(text.begin(), text.begin() + first_line, ','));
  const size_t width = std::min<size_t>(commas + 1, 64);
  std::istringstream in(text);
  flipnet::testing::expect_tool_error_or_success([&] {
    flipnet::tools::ObservationCsv csv(in, "fuzz.csv", width);
    std::vector<float> row;
    while (csv.next(row)) {
      FLIPNET_FUZZ_REQUIRE(row.size() == width);
      for (float v : row) FLIPNET_FUZZ_REQUIRE(std::isfinite(v));
    }
  });
  return 0;
}

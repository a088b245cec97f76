// Fuzz target: a GOPS run's config.json -> GopsConfig. What it accepts must be what the exporter
// relies on: positive dimensions and per-action limits of action_dim entries.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tests/fuzz/tool_input.h"
#include "tools/export/checkpoint/gops_run.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<uint8_t> bytes(data, data + size);
  flipnet::testing::expect_tool_error_or_success([&] {
    const flipnet::tools::GopsConfig config =
        flipnet::tools::parse_gops_config(bytes, "fuzz/config.json");
    FLIPNET_FUZZ_REQUIRE(config.obs_dim > 0 && config.action_dim > 0);
    const auto action_dim = static_cast<size_t>(config.action_dim);
    FLIPNET_FUZZ_REQUIRE(config.action_high.empty() || config.action_high.size() == action_dim);
    FLIPNET_FUZZ_REQUIRE(config.action_low.empty() || config.action_low.size() == action_dim);
  });
  return 0;
}

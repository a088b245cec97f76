// Fuzz target: a torch.save zip (the zip directory, data.pkl, the records) -> TensorMap. Every
// tensor read must hold exactly numel values.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tests/fuzz/tool_input.h"
#include "tools/export/checkpoint/torch_checkpoint.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<uint8_t> bytes(data, data + size);
  flipnet::testing::expect_tool_error_or_success([&] {
    const flipnet::tools::TensorMap tensors = flipnet::tools::read_torch_zip(bytes, "fuzz.pt");
    for (const auto& [name, tensor] : tensors) {
      FLIPNET_FUZZ_REQUIRE(!name.empty());
      FLIPNET_FUZZ_REQUIRE(tensor.values.size() == static_cast<size_t>(tensor.numel()));
    }
  });
  return 0;
}

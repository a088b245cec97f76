// Fuzz target: bytes -> BlobView -> Model -> Policy, its self-test and some steps, and the CAN
// binding's prepare. Any step may refuse the input; none may crash, read outside the blob, or
// return an ok status with a non-finite action.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "runtime/blob_view.h"
#include "runtime/can/io_binding.h"
#include "runtime/can/observation_slots.h"
#include "runtime/model.h"
#include "runtime/policy.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

// Larger arenas are legal but would only measure the allocator: the shipped models need < 2 MB.
constexpr size_t kMaxArenaBytes = size_t{64} << 20;

void step_a_while(flipnet::Policy& policy, const flipnet::Model& model) {
  std::vector<float> observation(model.obs_dim, 0.25f);
  std::vector<float> action(model.action_dim, 0.0f);
  for (uint32_t i = 0; i < model.obs_len + 2; ++i) {
    observation[i % model.obs_dim] = static_cast<float>(i) * 0.5f - 1.0f;
    const flipnet::Status stepped =
        policy.step({observation.data(), observation.size()}, {action.data(), action.size()});
    if (!stepped.ok()) continue;
    for (float a : action) FLIPNET_FUZZ_REQUIRE(std::isfinite(a));
  }
}

void prepare_binding(const flipnet::BlobView& view, const flipnet::Model& model) {
  flipnet::can::IoBinding binding;
  if (!flipnet::can::prepare_io_binding(view, model, &binding).ok()) return;
  for (uint32_t m = 0; m < binding.message_count; ++m)
    FLIPNET_FUZZ_REQUIRE(binding.message_name(m));
  for (uint32_t s = 0; s < binding.signal_count; ++s) FLIPNET_FUZZ_REQUIRE(binding.signal_name(s));
  flipnet::can::ObservationSlots slots;
  FLIPNET_FUZZ_REQUIRE(slots.init(binding).ok());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  flipnet::testing::AlignedInput input(data, size);
  flipnet::BlobView view;
  if (!flipnet::BlobView::open({input.data(), input.size()}, &view).ok()) return 0;
  flipnet::Model model;
  if (!flipnet::prepare_model(view, &model).ok()) return 0;
  FLIPNET_FUZZ_REQUIRE(model.obs_dim > 0 && model.action_dim > 0 && model.obs_len > 0);
  prepare_binding(view, model);

  const size_t arena_bytes = flipnet::Policy::arena_bytes(model);
  if (arena_bytes == 0 || arena_bytes > kMaxArenaBytes) return 0;
  std::vector<uint8_t> storage(arena_bytes + 16);
  const auto address = reinterpret_cast<uintptr_t>(storage.data());
  uint8_t* arena = storage.data() + (16 - address % 16) % 16;
  flipnet::Policy policy;
  if (!policy.init(model, {arena, arena_bytes}).ok()) return 0;
  float worst_error = 0.0f;
  (void)policy.run_self_test(&worst_error);
  step_a_while(policy, model);
  return 0;
}

// Bytes -> BlobView -> Model -> Policy over an aligned arena of exactly the reported size: the
// start-up of a blob already in memory, as the tests and bench/ need it (loaded_policy.h starts
// one from a file).
#pragma once

#include <cstdint>
#include <vector>

#include "runtime/blob_view.h"
#include "runtime/model.h"
#include "runtime/policy.h"
#include "runtime/span.h"

namespace flipnet::linux_port {

// A blob opened, prepared and bound to a policy over an aligned arena of exactly the reported size.
struct OpenedPolicy {
  BlobView view;
  Model model;
  Policy policy;
  std::vector<uint8_t> storage;
  MutableByteSpan arena;

  // False (and a partly built object) if any step is refused.
  bool open(ByteSpan bytes) {
    if (!BlobView::open(bytes, &view).ok() || !prepare_model(view, &model).ok()) return false;
    const size_t bytes_needed = Policy::arena_bytes(model);
    if (bytes_needed == 0 || bytes_needed > (size_t{1} << 26)) return false;
    storage.assign(bytes_needed + 16, 0);
    const auto address = reinterpret_cast<uintptr_t>(storage.data());
    arena = MutableByteSpan(storage.data() + ((16 - address % 16) % 16), bytes_needed);
    return policy.init(model, arena).ok();
  }
};

}  // namespace flipnet::linux_port

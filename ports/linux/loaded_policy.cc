#include "ports/linux/loaded_policy.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace flipnet::linux_port {

LoadedPolicy::~LoadedPolicy() {
  std::free(arena_);
}

bool LoadedPolicy::load(const char* path, bool self_test, char* error, size_t error_size) {
  // A second load would free weights and arena the initialised policy still points into.
  if (attempted_) {
    std::snprintf(error, error_size, "%s: a LoadedPolicy loads one blob; use a new one", path);
    return false;
  }
  attempted_ = true;
  if (!file_.read(path, error, error_size)) return false;
  char reason[160];
  Status status = BlobView::open(file_.bytes(), &view_);
  if (status.ok()) status = prepare_model(view_, &model_);
  if (!status.ok()) {
    std::snprintf(error, error_size, "%s: %s", path, format_status(status, reason, sizeof reason));
    return false;
  }
  arena_size_ = Policy::arena_bytes(model_);
  if (arena_size_ == 0) {
    std::snprintf(error, error_size, "%s: model cannot run on this runtime", path);
    return false;
  }
  arena_ = static_cast<uint8_t*>(std::aligned_alloc(16, (arena_size_ + 15) / 16 * 16));
  if (arena_ == nullptr) {
    std::snprintf(error, error_size, "%s: out of memory for a %zu-byte arena", path, arena_size_);
    return false;
  }
  std::memset(arena_, 0, arena_size_);  // touch every page now, not on the first step
  status = policy_.init(model_, MutableByteSpan(arena_, arena_size_));
  if (status.ok() && self_test && model_.self_test_input.record != nullptr) {
    float worst = 0.0f;
    status = policy_.run_self_test(&worst);
    if (!status.ok()) {
      std::snprintf(error, error_size, "%s: %s, worst relative error %.3g", path,
                    format_status(status, reason, sizeof reason), static_cast<double>(worst));
      return false;
    }
  }
  if (!status.ok()) {
    std::snprintf(error, error_size, "%s: %s", path, format_status(status, reason, sizeof reason));
    return false;
  }
  return true;
}

}  // namespace flipnet::linux_port

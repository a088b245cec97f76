// A blob file turned into a running Policy: file bytes, validated view, prepared model and an
// arena sized by the model, owned together. What every Linux program (replay, latency, ECU
// firmware) does at start, in one place.
#pragma once

#include <cstddef>
#include <cstdint>

#include "ports/linux/file_bytes.h"
#include "runtime/blob_view.h"
#include "runtime/model.h"
#include "runtime/policy.h"

namespace flipnet::linux_port {

class LoadedPolicy {
 public:
  LoadedPolicy() = default;
  LoadedPolicy(const LoadedPolicy&) = delete;
  LoadedPolicy& operator=(const LoadedPolicy&) = delete;
  ~LoadedPolicy();

  // Reads, validates, prepares and inits; runs the blob's self-test when `self_test` is true
  // (a blob without one passes). On failure writes "PATH: reason" to `error`. Call it once.
  bool load(const char* path, bool self_test, char* error, size_t error_size);

  Policy& policy() { return policy_; }
  const Model& model() const { return model_; }
  const BlobView& view() const { return view_; }
  size_t arena_size() const { return arena_size_; }

 private:
  FileBytes file_;
  BlobView view_;
  Model model_;
  Policy policy_;
  uint8_t* arena_ = nullptr;
  size_t arena_size_ = 0;
  bool attempted_ = false;
};

}  // namespace flipnet::linux_port

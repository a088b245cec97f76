// A blob turned into a running Policy: bytes (read from a file into 16-byte aligned memory, or a
// blob already in memory), validated view, prepared model, the CAN binding when the blob has one
// (every section present is validated, whatever the program uses) and an arena sized by the
// model, owned together. What every Linux program (replay, latency, ECU firmware), the tests and
// microbench/ do at start, in one place.
#pragma once

#include <cstddef>
#include <cstdint>

#include "runtime/blob_view.h"
#include "runtime/can/io_binding.h"
#include "runtime/model.h"
#include "runtime/policy.h"
#include "runtime/span.h"

namespace flipnet::linux_port {

// The largest blob file load() reads: 256 MiB is 3 times the largest blob the exporter's limits
// allow (2^24 weights, 64 MiB, plus the filter kernel and the self-test); the largest shipped
// blob (models/benchmark/humanoid.flip) is 650 KiB.
constexpr size_t kMaxBlobFileBytes = size_t{256} << 20;

class LoadedPolicy {
 public:
  LoadedPolicy() = default;
  LoadedPolicy(const LoadedPolicy&) = delete;
  LoadedPolicy& operator=(const LoadedPolicy&) = delete;
  ~LoadedPolicy();

  // Reads the file, then opens its bytes as open() does. On failure writes "PATH: reason" to
  // `error`. Call load or open once. The header is read and checked first (magic, the size it
  // declares against the file's, kMaxBlobFileBytes), so a large file that is no blob is never read.
  bool load(const char* path, bool self_test, char* error, size_t error_size);

  // Validates, prepares and inits on `bytes` (16-byte aligned; they must outlive this object);
  // runs the blob's self-test when `self_test` is true (a blob without one passes). On failure
  // writes "blob: reason" to `error` (which may be null with error_size 0).
  bool open(ByteSpan bytes, bool self_test = false, char* error = nullptr, size_t error_size = 0);

  Policy& policy() { return policy_; }
  const Model& model() const { return model_; }
  const BlobView& view() const { return view_; }
  // The prepared CAN binding; prepared() is false when the blob has no kIo section.
  const can::IoBinding& io_binding() const { return io_binding_; }
  size_t arena_size() const { return arena_size_; }
  MutableByteSpan arena() const { return MutableByteSpan(arena_, arena_size_); }

 private:
  bool open_as(const char* name, ByteSpan bytes, bool self_test, char* error, size_t error_size);

  uint8_t* file_ = nullptr;  // load's bytes, 16-byte aligned
  BlobView view_;
  Model model_;
  can::IoBinding io_binding_;
  Policy policy_;
  uint8_t* arena_ = nullptr;
  size_t arena_size_ = 0;
  bool attempted_ = false;
};

}  // namespace flipnet::linux_port

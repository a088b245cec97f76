// The exporter's last step and --inspect's first: hand the blob to the real runtime
// (BlobView::open, prepare_model, Policy::init, run_self_test and, for a CAN binding,
// prepare_io_binding) so nothing is written or
// described that the runtime would refuse or compute differently.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "runtime/status.h"

namespace flipnet::tools {

struct RuntimeCheck {
  flipnet::Status open;       // BlobView::open
  flipnet::Status prepare;    // prepare_model (when open is ok)
  flipnet::Status init;       // Policy::init (when prepare is ok)
  flipnet::Status self_test;  // Policy::run_self_test (when init is ok)
  flipnet::Status binding;    // can::prepare_io_binding (when prepare is ok and a kIo exists)
  size_t arena_bytes = 0;     // Policy::arena_bytes
  float worst_error = 0.0f;   // from run_self_test
  bool ok() const {
    return open.ok() && prepare.ok() && init.ok() && self_test.ok() && binding.ok();
  }
  std::string first_error() const;  // "BlobView::open: CRC mismatch ..." or ""
};

RuntimeCheck check_with_runtime(const uint8_t* data, size_t size);

// check_with_runtime, throwing ToolError("<what>: the runtime rejects it: ...") on failure.
void require_runtime_accepts(const uint8_t* data, size_t size, const std::string& what);

std::string status_text(const flipnet::Status& status);

}  // namespace flipnet::tools

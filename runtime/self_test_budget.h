// What the blob's self-test may cost: Policy::run_self_test runs every one of its rows at load,
// in replay, --inspect and the ECU, so prepare_model bounds the rows, and the rows times the
// multiply-adds of one step, before any step runs. The exporter checks the same budget before it
// builds a blob (tools/export/model_limits.cc).
#pragma once

#include <cstdint>

#include "runtime/model.h"
#include "runtime/status.h"

namespace flipnet {

// The exporter writes obs_len + 3 rows, 4099 at the runtime's longest window (4096): twice that.
constexpr uint32_t kMaxSelfTestRows = 8192;
// The largest real self-test is about 1e7 multiply-adds (cheetah's shape at obs_len 128: 131
// rows of 75 k); 2^32 is 400 times that, about 0.3 s on the host and a few seconds on an ECU.
constexpr uint64_t kMaxSelfTestMultiplyAdds = uint64_t{1} << 32;

// Multiply-adds of one Policy::step from the model's shapes alone (filter, layers, LipsNet's
// Jacobian rows); reads only dimensions, layer counts and each layer's inputs and outputs.
uint64_t step_multiply_adds(const Model& model);

// kSelfTestTooLong naming the row limit or the work limit and the value over it.
Status check_self_test_budget(const Model& model, uint32_t rows);

}  // namespace flipnet

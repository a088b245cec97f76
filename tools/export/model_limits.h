// The largest model the exporter builds a blob of, checked on the ModelSpec before the work that
// grows with it (the reference policy's transforms and Jacobian, the derived tensors, the
// self-test). Each bound admits the largest real models many times over: the GOPS runs under
// tests/fixtures/third_party (obs_dim 3 and 26, hidden 64), the humanoid benchmark shape (obs_dim
// 348, hidden 256, 256, action 17, obs_len 8) and the obs_len sweep up to 128 of microbench/.
#pragma once

#include <cstdint>

#include "tools/export/model_spec.h"

namespace flipnet::tools {

// The runtime's longest window (runtime/model.cc kMaxWindow); 32 times the longest in use, 128.
constexpr uint32_t kMaxObsLen = 4096;
// obs_dim, every hidden width, action_dim: 47 times humanoid's 348 inputs, 64 times its 256.
constexpr uint32_t kMaxWidth = 16384;
// obs_len x obs_dim, the size of the reference's 2-D transform: 377 times humanoid's 8 x 348.
constexpr uint64_t kMaxWindowValues = uint64_t{1} << 20;
// Weights of every layer together (policy and K): 100 times humanoid's 160 k.
constexpr uint64_t kMaxWeights = uint64_t{1} << 24;
// LipsNet: the reference's forward-mode Jacobian costs weights x obs_dim multiply-adds per
// evaluation; a humanoid-sized LipsNet needs 5.6e7, 19 times under this.
constexpr uint64_t kMaxJacobianMultiplyAdds = uint64_t{1} << 30;
// LipsNet: the widest Jacobian the reference holds (layer outputs x obs_dim doubles), 128 MiB;
// humanoid-sized, 348 x 348.
constexpr uint64_t kMaxJacobianValues = uint64_t{1} << 24;

// Throws ToolError naming the first bound `spec` exceeds, its value and the limit; then the
// runtime's self-test budget (runtime/self_test_budget.h) for obs_len + 3 rows.
void check_model_limits(const ModelSpec& spec);

}  // namespace flipnet::tools

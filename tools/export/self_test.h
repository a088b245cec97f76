// The blob's self-test vector: obs_len + 3 raw observations from a fixed seed, each feature drawn
// uniformly so that the network input (o + shift) * scale lies in [-a, a), rounded to float32 as
// the runtime will see them; the expected action after the last one comes from the double
// reference policy (one full evaluation per draw: the steps before only fill its window). a is 1,
// or the first of 1/2, 1/4, ... 1/1024 for which no action sits in a saturated tanh (output map, or
// a tanh/sigmoid output activation), where it would hide errors in the network. The runtime replays
// it from reset (Policy::run_self_test).
#pragma once

#include <cstdint>
#include <vector>

#include "tools/export/model_spec.h"

namespace flipnet::tools {

constexpr double kSelfTestTolerance = 1e-4;  // |a - e| <= tol * max(1, |e|) per action
// Rows beyond the window: obs_len rows fill it (through the start-of-episode padding), and 3 more
// push the oldest out, so the ring's wrap-around and the spectra it drops are checked too. At the
// runtime's longest window (4096) that is 4099 rows, under its kMaxSelfTestRows.
constexpr uint32_t kSelfTestRowsPastWindow = 3;

struct SelfTestVector {
  uint32_t steps = 0;
  std::vector<double> inputs;    // steps x obs_dim, raw observations, float32-exact
  std::vector<double> expected;  // action_dim
  double tolerance = kSelfTestTolerance;
};

// obs_len + kSelfTestRowsPastWindow.
uint32_t self_test_rows(const ModelSpec& spec);

// Throws ToolError if the reference action is not finite.
SelfTestVector make_self_test(const ModelSpec& spec);

}  // namespace flipnet::tools

// How long the long-stream tests run. Natively: the full length each test names. Under an
// emulator (a cross build's tests under qemu-user, FLIPNET_STREAM_DIVISOR) a tenth of it: each
// step costs 50-100 times more there, and the shorter stream runs the same code (every ring slot
// and window position many times over, the resets, each kernel), since nothing in a step depends
// on how many came before it. docs/targets.md says how to run the full length on a target.
#pragma once

#include <algorithm>
#include <cstdint>

#ifndef FLIPNET_STREAM_DIVISOR
#define FLIPNET_STREAM_DIVISOR 1
#endif

namespace flipnet::testing {

// `native_steps` shortened for this build, never below `minimum`.
inline uint64_t stream_steps(uint64_t native_steps, uint64_t minimum = 50) {
  return std::max<uint64_t>(std::min(native_steps, minimum), native_steps / FLIPNET_STREAM_DIVISOR);
}

}  // namespace flipnet::testing

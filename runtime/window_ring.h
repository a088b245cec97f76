// Which ring slot holds the row of a given age, and which window position (row of the PyTorch
// window tensor) that age occupies. Shared by both filters so their order rules cannot drift.
#pragma once

#include <cstdint>

#include "runtime/blob_format.h"

namespace flipnet {

struct WindowRing {
  uint32_t length = 1;  // obs_len
  uint32_t count = 0;   // rows received since reset, saturating at length
  uint32_t newest = 0;  // slot of the newest row
  blob::WindowOrder order = blob::WindowOrder::kOldestFirst;
  blob::WindowPad pad = blob::WindowPad::kZeros;

  void reset() {
    count = 0;
    newest = length - 1;
  }
  // Advances and returns the slot the next row goes into.
  uint32_t advance() {
    newest = newest + 1 == length ? 0 : newest + 1;
    if (count < length) ++count;
    return newest;
  }
  uint32_t slot_of_age(uint32_t age) const {
    return newest >= age ? newest - age : newest + length - age;
  }
  // Padding ages (age >= count) take the positions no row holds. A short history is the tensor
  // of the count rows received, so its rows start at row 0 and rfft2's zero rows follow them.
  uint32_t position_of_age(uint32_t age) const {
    if (order == blob::WindowOrder::kNewestFirst) return age;
    if (pad != blob::WindowPad::kShortHistory) return length - 1 - age;
    return age < count ? count - 1 - age : age;
  }
  bool is_padding(uint32_t age) const { return age >= count; }
};

}  // namespace flipnet

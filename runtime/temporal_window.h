// The 1-D Fourier filter, folded by the exporter into per-feature taps over time: row 0 of the
// filtered window is y[d] = sum_t taps[t][d] * window[t][d], an FIR of obs_len*obs_dim
// multiply-adds over a ring of the last obs_len normalized rows.
#pragma once

#include <cstdint>

#include "runtime/arena.h"
#include "runtime/model.h"
#include "runtime/window_ring.h"

namespace flipnet {

class TemporalWindow {
 public:
  Status init(const Model& model, Arena& arena);
  void reset();
  void push(const float* row);
  void filtered_row(float* out) const;

 private:
  const Model* model_ = nullptr;
  WindowRing ring_;
  float* rows_ = nullptr;       // obs_len x obs_dim, by ring slot
  float* pad_row_ = nullptr;    // the row padding positions hold now
  float* reset_pad_ = nullptr;  // padding before any row: norm(0); 0 for a short history
};

}  // namespace flipnet

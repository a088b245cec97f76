// The 2-D Fourier filter kept incrementally (docs/policy-semantics.md section 3): a ring of the
// real spectra of the last obs_len rows. Filtering is L*(D/2+1) complex multiply-adds against
// the exporter's precomputed kernel G and one inverse real FFT, instead of rfft2 + irfft2.
#pragma once

#include <cstdint>

#include "runtime/arena.h"
#include "runtime/model.h"
#include "runtime/real_fft.h"
#include "runtime/window_ring.h"

namespace flipnet {

class SpectralWindow {
 public:
  // Carves its memory from `arena`; when the arena is measuring it only adds up sizes.
  Status init(const Model& model, Arena& arena);
  void reset();
  // Takes a normalized row (obs_dim values).
  void push(const float* row);
  // Writes row 0 of the filtered window (obs_dim values).
  void filtered_row(float* out);

 private:
  const Model* model_ = nullptr;
  uint32_t bins_ = 0;
  WindowRing ring_;
  ComplexFloat* spectra_ = nullptr;        // obs_len x bins, by ring slot
  ComplexFloat* pad_spectrum_ = nullptr;   // the spectrum padding rows have now
  ComplexFloat* zero_spectrum_ = nullptr;  // spectrum of norm(0): padding before any row
  ComplexFloat* sum_ = nullptr;            // bins
  RealFft fft_;                            // one plan serves both directions
};

}  // namespace flipnet

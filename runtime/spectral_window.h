// The 2-D Fourier filter kept incrementally (docs/policy-semantics.md section 3): a ring of the
// real spectra of the last obs_len rows. Filtering is L*(D/2+1) complex multiply-adds against
// the exporter's precomputed kernel G and one inverse real FFT, instead of rfft2 + irfft2.
// Spectra and kernel are kept split (all real parts, then all imaginary parts) so the
// multiply-adds run as plain vector loops (runtime/kernels/spectrum_kernel.h).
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
  // Writes the spectrum of that row before the inverse FFT, split: the obs_dim/2+1 real parts,
  // then the imaginary parts (2 * bins() floats), for a first layer with the inverse folded in
  // (runtime/packed_mlp.h).
  void filtered_spectrum(float* out) const;
  uint32_t bins() const { return bins_; }

 private:
  const Model* model_ = nullptr;
  const kernels::KernelSet* kernels_ = nullptr;
  uint32_t bins_ = 0;
  WindowRing ring_;
  // Split spectra of 2 * bins floats each.
  float* spectra_ = nullptr;       // obs_len of them, by ring slot
  float* kernel_ = nullptr;        // obs_len of them, by window position (the blob's G, split)
  float* pad_spectrum_ = nullptr;  // the spectrum padding rows have now
  float* reset_pad_ = nullptr;     // padding's spectrum at reset: of norm(0), 0 for a short history
  float* sum_ = nullptr;
  ComplexFloat* transform_ = nullptr;  // bins, the FFT's interleaved input or output
  RealFft fft_;                        // one plan serves both directions
};

}  // namespace flipnet

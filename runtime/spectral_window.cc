#include "runtime/spectral_window.h"

#include "runtime/input_stage.h"

namespace flipnet {

Status SpectralWindow::init(const Model& model, Arena& arena) {
  model_ = &model;
  bins_ = model.obs_dim / 2 + 1;
  ring_.length = model.obs_len;
  ring_.order = model.window_order;
  spectra_ = arena.allocate<ComplexFloat>(size_t{model.obs_len} * bins_);
  pad_spectrum_ = arena.allocate<ComplexFloat>(bins_);
  zero_spectrum_ = arena.allocate<ComplexFloat>(bins_);
  sum_ = arena.allocate<ComplexFloat>(bins_);
  float* scratch = arena.allocate<float>(model.obs_dim);
  const size_t fft_bytes = RealFft::required_bytes(model.obs_dim);
  if (fft_bytes == 0) return Status::Error(ErrorCode::kFftUnsupported, "obs_dim", model.obs_dim);
  MutableByteSpan fft_memory = arena.allocate_span(fft_bytes);
  if (arena.is_measuring() || arena.overflowed()) return Status::Ok();  // caller checks size

  FLIPNET_RETURN_IF_ERROR(fft_.init(model.obs_dim, fft_memory));
  // Zero padding means zero network inputs, which the norm still maps (LayerNorm: to its bias).
  for (uint32_t i = 0; i < model.obs_dim; ++i) scratch[i] = 0.0f;
  normalize_row(model, scratch, scratch);
  fft_.forward(scratch, zero_spectrum_);
  reset();
  return Status::Ok();
}

void SpectralWindow::reset() {
  ring_.reset();
  for (uint32_t v = 0; v < bins_; ++v) pad_spectrum_[v] = zero_spectrum_[v];
}

void SpectralWindow::push(const float* row) {
  const uint32_t slot = ring_.advance();
  ComplexFloat* spectrum = spectra_ + size_t{slot} * bins_;
  fft_.forward(row, spectrum);
  if (ring_.count == 1 && model_->window_pad == blob::WindowPad::kFirst) {
    for (uint32_t v = 0; v < bins_; ++v) pad_spectrum_[v] = spectrum[v];
  }
}

void SpectralWindow::filtered_row(float* out) {
  const auto* kernel = reinterpret_cast<const ComplexFloat*>(model_->spectral_kernel);
  for (uint32_t v = 0; v < bins_; ++v) sum_[v] = ComplexFloat{0.0f, 0.0f};
  for (uint32_t age = 0; age < ring_.length; ++age) {
    const ComplexFloat* s =
        ring_.is_padding(age) ? pad_spectrum_ : spectra_ + size_t{ring_.slot_of_age(age)} * bins_;
    const ComplexFloat* g = kernel + size_t{ring_.position_of_age(age)} * bins_;
    for (uint32_t v = 0; v < bins_; ++v) {
      sum_[v].re += s[v].re * g[v].re - s[v].im * g[v].im;
      sum_[v].im += s[v].re * g[v].im + s[v].im * g[v].re;
    }
  }
  fft_.inverse(sum_, out);
}

}  // namespace flipnet

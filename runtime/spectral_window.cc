#include "runtime/spectral_window.h"

#include "runtime/input_stage.h"

namespace flipnet {
namespace {

void split(const ComplexFloat* in, uint32_t bins, float* out) {
  for (uint32_t v = 0; v < bins; ++v) {
    out[v] = in[v].re;
    out[bins + v] = in[v].im;
  }
}

void copy(const float* in, uint32_t count, float* out) {
  for (uint32_t i = 0; i < count; ++i) out[i] = in[i];
}

}  // namespace

Status SpectralWindow::init(const Model& model, Arena& arena) {
  model_ = &model;
  kernels_ = &model.policy_layers[0].kernel_set();
  bins_ = model.obs_dim / 2 + 1;
  ring_.length = model.obs_len;
  ring_.order = model.window_order;
  ring_.pad = model.window_pad;
  const size_t spectrum = 2 * size_t{bins_};
  spectra_ = arena.allocate<float>(model.obs_len * spectrum);
  kernel_ = arena.allocate<float>(model.obs_len * spectrum);
  pad_spectrum_ = arena.allocate<float>(spectrum);
  reset_pad_ = arena.allocate<float>(spectrum);
  sum_ = arena.allocate<float>(spectrum);
  transform_ = arena.allocate<ComplexFloat>(bins_);
  float* scratch = arena.allocate<float>(model.obs_dim);
  const size_t fft_bytes = RealFft::required_bytes(model.obs_dim);
  if (fft_bytes == 0) return Status::Error(ErrorCode::kFftUnsupported, "obs_dim", model.obs_dim);
  MutableByteSpan fft_memory = arena.allocate_span(fft_bytes);
  if (arena.is_measuring() || arena.overflowed()) return Status::Ok();  // caller checks size

  FLIPNET_RETURN_IF_ERROR(fft_.init(model.obs_dim, fft_memory));
  const auto* kernel = reinterpret_cast<const ComplexFloat*>(model.spectral_kernel);
  for (uint32_t position = 0; position < model.obs_len; ++position)
    split(kernel + size_t{position} * bins_, bins_, kernel_ + position * spectrum);
  // Zero padding means zero network inputs, which the norm still maps (LayerNorm: to its bias);
  // rfft2 zero-fills a short history after the norm, so its padding rows stay zero.
  for (uint32_t i = 0; i < model.obs_dim; ++i) scratch[i] = 0.0f;
  if (model.window_pad != blob::WindowPad::kShortHistory) normalize_row(model, scratch, scratch);
  fft_.forward(scratch, transform_);
  split(transform_, bins_, reset_pad_);
  reset();
  return Status::Ok();
}

void SpectralWindow::reset() {
  ring_.reset();
  copy(reset_pad_, 2 * bins_, pad_spectrum_);
}

void SpectralWindow::push(const float* row) {
  const uint32_t slot = ring_.advance();
  float* spectrum = spectra_ + size_t{slot} * 2 * bins_;
  fft_.forward(row, transform_);
  split(transform_, bins_, spectrum);
  if (ring_.count == 1 && model_->window_pad == blob::WindowPad::kFirst)
    copy(spectrum, 2 * bins_, pad_spectrum_);
}

void SpectralWindow::filtered_spectrum(float* out) const {
  const size_t spectrum = 2 * size_t{bins_};
  for (size_t i = 0; i < spectrum; ++i) out[i] = 0.0f;
  for (uint32_t age = 0; age < ring_.length; ++age) {
    const float* s =
        ring_.is_padding(age) ? pad_spectrum_ : spectra_ + ring_.slot_of_age(age) * spectrum;
    const float* g = kernel_ + ring_.position_of_age(age) * spectrum;
    kernels_->complex_multiply_add(s, s + bins_, g, g + bins_, bins_, out, out + bins_);
  }
}

void SpectralWindow::filtered_row(float* out) {
  filtered_spectrum(sum_);
  for (uint32_t v = 0; v < bins_; ++v) transform_[v] = ComplexFloat{sum_[v], sum_[bins_ + v]};
  fft_.inverse(transform_, out);
}

}  // namespace flipnet

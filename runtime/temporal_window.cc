#include "runtime/temporal_window.h"

#include "runtime/input_stage.h"

namespace flipnet {

Status TemporalWindow::init(const Model& model, Arena& arena) {
  model_ = &model;
  ring_.length = model.obs_len;
  ring_.order = model.window_order;
  ring_.pad = model.window_pad;
  rows_ = arena.allocate<float>(size_t{model.obs_len} * model.obs_dim);
  pad_row_ = arena.allocate<float>(model.obs_dim);
  reset_pad_ = arena.allocate<float>(model.obs_dim);
  if (arena.is_measuring() || arena.overflowed()) return Status::Ok();
  // As the 2-D filter: norm(0), except that a short history's padding rows stay zero.
  for (uint32_t i = 0; i < model.obs_dim; ++i) reset_pad_[i] = 0.0f;
  if (model.window_pad != blob::WindowPad::kShortHistory)
    normalize_row(model, reset_pad_, reset_pad_);
  reset();
  return Status::Ok();
}

void TemporalWindow::reset() {
  ring_.reset();
  for (uint32_t i = 0; i < model_->obs_dim; ++i) pad_row_[i] = reset_pad_[i];
}

void TemporalWindow::push(const float* row) {
  const uint32_t slot = ring_.advance();
  float* dst = rows_ + size_t{slot} * model_->obs_dim;
  for (uint32_t i = 0; i < model_->obs_dim; ++i) dst[i] = row[i];
  if (ring_.count == 1 && model_->window_pad == blob::WindowPad::kFirst) {
    for (uint32_t i = 0; i < model_->obs_dim; ++i) pad_row_[i] = row[i];
  }
}

void TemporalWindow::filtered_row(float* out) const {
  const uint32_t d = model_->obs_dim;
  for (uint32_t i = 0; i < d; ++i) out[i] = 0.0f;
  for (uint32_t age = 0; age < ring_.length; ++age) {
    const float* r = ring_.is_padding(age) ? pad_row_ : rows_ + size_t{ring_.slot_of_age(age)} * d;
    const float* taps = model_->temporal_taps + size_t{ring_.position_of_age(age)} * d;
    for (uint32_t i = 0; i < d; ++i) out[i] += taps[i] * r[i];
  }
}

}  // namespace flipnet

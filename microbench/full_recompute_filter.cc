#include "microbench/full_recompute_filter.h"

#include <cstring>

namespace flipnet::microbench {

FullRecomputeFilter::FullRecomputeFilter(const std::vector<std::complex<double>>& kernel,
                                         uint32_t obs_len, uint32_t obs_dim)
    : len_(obs_len),
      dim_(obs_dim),
      bins_(obs_dim / 2 + 1),
      row_fft_memory_(RealFft::required_bytes(obs_dim)),
      spectrum_(size_t{obs_len} * bins_),
      column_(obs_len),
      column_spectrum_(obs_len),
      rows_(size_t{obs_len} * obs_dim) {
  const double scale = 1.0 / (static_cast<double>(obs_len) * obs_dim);
  for (const auto& k : kernel) {
    kernel_.push_back({static_cast<float>(k.real() * scale), static_cast<float>(k.imag() * scale)});
  }
  // Out of place only: KISS FFT allocates for in-place transforms.
  column_forward_ = kiss_fft_alloc(static_cast<int>(obs_len), 0, nullptr, nullptr);
  column_inverse_ = kiss_fft_alloc(static_cast<int>(obs_len), 1, nullptr, nullptr);
  ok_ = kernel_.size() == spectrum_.size() && column_forward_ != nullptr &&
        column_inverse_ != nullptr && row_fft_.init(obs_dim, row_fft_memory_.mutable_span()).ok();
}

FullRecomputeFilter::~FullRecomputeFilter() {
  kiss_fft_free(column_forward_);
  kiss_fft_free(column_inverse_);
}

void FullRecomputeFilter::apply(const float* window, float* row0) {
  for (uint32_t t = 0; t < len_; ++t) {
    row_fft_.forward(window + size_t{t} * dim_, spectrum_.data() + size_t{t} * bins_);
  }
  for (uint32_t v = 0; v < bins_; ++v) {
    for (uint32_t t = 0; t < len_; ++t) {
      const ComplexFloat& s = spectrum_[size_t{t} * bins_ + v];
      column_[t] = {s.re, s.im};
    }
    kiss_fft(column_forward_, column_.data(), column_spectrum_.data());
    for (uint32_t t = 0; t < len_; ++t) {
      const kiss_fft_cpx a = column_spectrum_[t], k = kernel_[size_t{t} * bins_ + v];
      column_spectrum_[t] = {a.r * k.r - a.i * k.i, a.r * k.i + a.i * k.r};
    }
    kiss_fft(column_inverse_, column_spectrum_.data(), column_.data());
    for (uint32_t t = 0; t < len_; ++t)
      spectrum_[size_t{t} * bins_ + v] = {column_[t].r, column_[t].i};
  }
  for (uint32_t t = 0; t < len_; ++t) {
    row_fft_.inverse(spectrum_.data() + size_t{t} * bins_, rows_.data() + size_t{t} * dim_);
  }
  std::memcpy(row0, rows_.data(), dim_ * sizeof(float));
}

}  // namespace flipnet::microbench

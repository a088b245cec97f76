// The 2-D filter as FlipNet.py computes it, every step over the whole window: rfft2 (obs_len real
// FFTs of the rows, obs_dim/2+1 complex FFTs of the columns), times the kernel K, irfft2 (the
// inverse column FFTs, then obs_len inverse real FFTs of the rows), keeping row 0. This is the
// cost a naive streaming implementation pays; the runtime's SpectralWindow avoids it.
#pragma once

#include <kiss_fft.h>

#include <complex>
#include <cstdint>
#include <vector>

#include "runtime/real_fft.h"
#include "tools/common/aligned_bytes.h"

namespace flipnet::microbench {

class FullRecomputeFilter {
 public:
  // kernel: FlipNet's filter_kernel, (obs_len, obs_dim/2+1) complex, row-major.
  FullRecomputeFilter(const std::vector<std::complex<double>>& kernel, uint32_t obs_len,
                      uint32_t obs_dim);
  ~FullRecomputeFilter();
  FullRecomputeFilter(const FullRecomputeFilter&) = delete;
  FullRecomputeFilter& operator=(const FullRecomputeFilter&) = delete;

  bool ok() const { return ok_; }
  // window: obs_len x obs_dim in the network's row order; writes y[0, :] (obs_dim values).
  void apply(const float* window, float* row0);

 private:
  uint32_t len_;
  uint32_t dim_;
  uint32_t bins_;
  bool ok_ = false;
  std::vector<kiss_fft_cpx> kernel_;  // K / (L*D): the two norm='ortho' scalings
  tools::AlignedBytes row_fft_memory_;
  RealFft row_fft_;
  kiss_fft_cfg column_forward_ = nullptr;
  kiss_fft_cfg column_inverse_ = nullptr;
  std::vector<ComplexFloat> spectrum_;  // obs_len x bins
  std::vector<kiss_fft_cpx> column_;
  std::vector<kiss_fft_cpx> column_spectrum_;
  std::vector<float> rows_;  // the whole inverse, obs_len x obs_dim
};

}  // namespace flipnet::microbench

// The 2-D filter folded into one matrix. Row 0 of the filtered window is linear in the window:
// y[n] = sum_t sum_d c_t[(n - d) mod D] X[t, d], with c_t = c2r_D(G[t, :]) (G as the exporter
// precomputes it), so it could ship as a D x (L*D) matrix and run as one dense layer: L*D^2
// multiply-adds a step, against the incremental filter's FFT pair and L*(D/2+1) complex ones.
#pragma once

#include <complex>
#include <cstdint>
#include <vector>

#include "runtime/dense_layer.h"

namespace flipnet::microbench {

class FoldedFilter {
 public:
  // kernel: FlipNet's filter_kernel, (obs_len, obs_dim/2+1) complex, row-major.
  FoldedFilter(const std::vector<std::complex<double>>& kernel, uint32_t obs_len, uint32_t obs_dim);
  FoldedFilter(const FoldedFilter&) = delete;
  FoldedFilter& operator=(const FoldedFilter&) = delete;

  // window: obs_len x obs_dim in the network's row order; writes y[0, :] (obs_dim values).
  void apply(const float* window, float* row0) const { layer_.forward(window, row0); }

 private:
  std::vector<float> matrix_;  // D x (L*D), row-major
  std::vector<float> zeros_;   // the layer's bias
  DenseLayer layer_;
};

}  // namespace flipnet::microbench

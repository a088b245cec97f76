#include "microbench/folded_filter.h"

#include "tools/export/dft.h"
#include "tools/export/spectral_kernel.h"

namespace flipnet::microbench {

FoldedFilter::FoldedFilter(const std::vector<std::complex<double>>& kernel, uint32_t obs_len,
                           uint32_t obs_dim)
    : matrix_(size_t{obs_dim} * obs_len * obs_dim), zeros_(obs_dim, 0.0f) {
  const uint32_t d = obs_dim, bins = d / 2 + 1, width = obs_len * d;
  const std::vector<tools::Complex> g = tools::spectral_g(kernel, obs_len, d);
  for (uint32_t t = 0; t < obs_len; ++t) {
    const std::vector<tools::Complex> row(g.begin() + size_t{t} * bins,
                                          g.begin() + size_t{t + 1} * bins);
    const std::vector<double> c = tools::c2r_direct(row, d);  // c_t
    for (uint32_t n = 0; n < d; ++n) {
      for (uint32_t j = 0; j < d; ++j) {
        matrix_[size_t{n} * width + size_t{t} * d + j] = static_cast<float>(c[(n + d - j) % d]);
      }
    }
  }
  layer_.weight = matrix_.data();
  layer_.bias = zeros_.data();
  layer_.inputs = width;
  layer_.outputs = d;
  layer_.activation = blob::Activation::kIdentity;
}

}  // namespace flipnet::microbench

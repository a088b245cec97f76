#include "tools/export/spectral_kernel.h"

namespace flipnet::tools {

std::vector<Complex> spectral_g(const std::vector<Complex>& kernel, uint32_t obs_len,
                                uint32_t obs_dim) {
  const uint32_t bins = obs_dim / 2 + 1;
  const double scale = 1.0 / (static_cast<double>(obs_len) * obs_dim);
  std::vector<Complex> g(size_t{obs_len} * bins);
  for (uint32_t t = 0; t < obs_len; ++t) {
    for (uint32_t v = 0; v < bins; ++v) {
      Complex sum;
      for (uint32_t u = 0; u < obs_len; ++u)
        sum += kernel[size_t{u} * bins + v] * twiddle(int64_t{u} * t, obs_len, -1);
      g[size_t{t} * bins + v] = sum * scale;
    }
  }
  return g;
}

std::vector<double> temporal_taps(const std::vector<Complex>& kernel, uint32_t obs_len,
                                  uint32_t obs_dim) {
  const uint32_t l = obs_len;
  std::vector<double> taps(size_t{l} * obs_dim);
  for (uint32_t t = 0; t < l; ++t) {
    for (uint32_t d = 0; d < obs_dim; ++d) {
      double sum = kernel[d].real();
      for (uint32_t k = 1; 2 * k < l; ++k)
        sum += 2.0 * (kernel[size_t{k} * obs_dim + d] * twiddle(int64_t{k} * t, l, -1)).real();
      if (l % 2 == 0) sum += ((t % 2) ? -1.0 : 1.0) * kernel[size_t{l / 2} * obs_dim + d].real();
      taps[size_t{t} * obs_dim + d] = sum / l;
    }
  }
  return taps;
}

std::vector<double> apply_spectral_g(const std::vector<Complex>& g, const std::vector<double>& x,
                                     uint32_t obs_len, uint32_t obs_dim) {
  const uint32_t bins = obs_dim / 2 + 1;
  std::vector<Complex> acc(bins);
  for (uint32_t t = 0; t < obs_len; ++t) {
    const std::vector<double> row(x.begin() + size_t{t} * obs_dim,
                                  x.begin() + size_t{t + 1} * obs_dim);
    const std::vector<Complex> f = rfft_direct(row);
    for (uint32_t v = 0; v < bins; ++v) acc[v] += f[v] * g[size_t{t} * bins + v];
  }
  return c2r_direct(acc, obs_dim);
}

std::vector<double> apply_temporal_taps(const std::vector<double>& taps,
                                        const std::vector<double>& x, uint32_t obs_len,
                                        uint32_t obs_dim) {
  std::vector<double> y(obs_dim, 0.0);
  for (uint32_t t = 0; t < obs_len; ++t) {
    for (uint32_t d = 0; d < obs_dim; ++d)
      y[d] += taps[size_t{t} * obs_dim + d] * x[size_t{t} * obs_dim + d];
  }
  return y;
}

}  // namespace flipnet::tools

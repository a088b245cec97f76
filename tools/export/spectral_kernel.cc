#include "tools/export/spectral_kernel.h"

#include "tools/export/fft.h"

namespace flipnet::tools {

// G[:, v] is the forward transform along time of K[:, v]; h[:, d] is c2r_L of conj(K[:, d]),
// since Re(K e^{-i a}) = Re(conj(K) e^{+i a}).
std::vector<Complex> spectral_g(const std::vector<Complex>& kernel, uint32_t obs_len,
                                uint32_t obs_dim) {
  const uint32_t bins = obs_dim / 2 + 1;
  const double scale = 1.0 / (static_cast<double>(obs_len) * obs_dim);
  FourierTransform forward(-1);
  std::vector<Complex> g(size_t{obs_len} * bins);
  std::vector<Complex> along_time(obs_len);
  for (uint32_t v = 0; v < bins; ++v) {
    for (uint32_t u = 0; u < obs_len; ++u) along_time[u] = kernel[size_t{u} * bins + v];
    const std::vector<Complex> f = forward(along_time);
    for (uint32_t t = 0; t < obs_len; ++t) g[size_t{t} * bins + v] = f[t] * scale;
  }
  return g;
}

std::vector<double> temporal_taps(const std::vector<Complex>& kernel, uint32_t obs_len,
                                  uint32_t obs_dim) {
  const uint32_t l = obs_len, bins = l / 2 + 1;
  FourierTransform inverse(+1);
  std::vector<double> taps(size_t{l} * obs_dim);
  std::vector<Complex> along_time(bins);
  for (uint32_t d = 0; d < obs_dim; ++d) {
    for (uint32_t k = 0; k < bins; ++k) along_time[k] = std::conj(kernel[size_t{k} * obs_dim + d]);
    const std::vector<double> h = c2r(along_time, l, inverse);
    for (uint32_t t = 0; t < l; ++t) taps[size_t{t} * obs_dim + d] = h[t] / l;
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

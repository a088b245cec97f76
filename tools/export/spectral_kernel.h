// FlipNet's filter_kernel K turned into what the runtime applies (docs/policy-semantics.md
// section 3), in double:
//   2-D: G[t, v] = sum_u K[u, v] e^{-2 pi i u t / L} / (L * D), shape (L, D/2+1), so that
//        y[0, :] = c2r_D( sum_t rfft_D(X[t, :])[v] * G[t, v] );
//   1-D: h[t, d] = ( Re K[0,d] + 2 sum_{k=1}^{ceil(L/2)-1} Re(K[k,d] e^{-2 pi i k t / L})
//                    + [L even] Re(K[L/2,d] (-1)^t) ) / L, shape (L, D), so that
//        y[0, d] = sum_t h[t, d] X[t, d].
#pragma once

#include <cstdint>
#include <vector>

#include "tools/export/dft.h"

namespace flipnet::tools {

// kernel: (obs_len, obs_dim/2+1) row-major.
std::vector<Complex> spectral_g(const std::vector<Complex>& kernel, uint32_t obs_len,
                                uint32_t obs_dim);

// kernel: (obs_len/2+1, obs_dim) row-major.
std::vector<double> temporal_taps(const std::vector<Complex>& kernel, uint32_t obs_len,
                                  uint32_t obs_dim);

// The runtime's formulas above, in double, on a window X (obs_len x obs_dim, as the network
// sees it): row 0 of the filter output.
std::vector<double> apply_spectral_g(const std::vector<Complex>& g, const std::vector<double>& x,
                                     uint32_t obs_len, uint32_t obs_dim);
std::vector<double> apply_temporal_taps(const std::vector<double>& taps,
                                        const std::vector<double>& x, uint32_t obs_len,
                                        uint32_t obs_dim);

}  // namespace flipnet::tools

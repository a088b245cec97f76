// y = W x + b for W repacked into row panels (runtime/packed_layer.h): kLanes consecutive rows
// form a panel, stored column by column, so one vector holds column c of kLanes rows and the
// product is a sum of (column vector) x (broadcast x[c]): no horizontal sums, which cost more
// than the multiply-adds on narrow layers. Up to kGroup panels are interleaved column by column,
// so the step streams the weights in one sequential pass with kGroup independent accumulators.
// Rows are zero-padded to a multiple of kLanes; `y` receives padded_rows values. Include after
// simd_vector.h.
#pragma once

#include <cstddef>
#include <cstdint>

namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE {

// 256 bytes of weights per column step measured fastest on Zen 5 for AVX2 (8 x 32 B) and
// AVX-512 (4 x 64 B); SSE2 stays at 8, past which its 16 registers spill (docs/performance.md).
constexpr uint32_t kGroup = kLanes >= 16 ? 4 : 8;

// G panels; a group of fewer than 4 also splits the columns over U accumulator sets, so at least
// four independent multiply-add chains run (an output layer of a few rows is one panel).
template <uint32_t G>
inline void panel_group(const float* p, const float* bias, uint32_t cols, const float* x,
                        float* y) {
  constexpr uint32_t U = G >= 4 ? 1 : 4 / G;
  FloatVector acc[U][G] = {};
#pragma GCC unroll 8
  for (uint32_t i = 0; i < G; ++i) acc[0][i] = load(bias + size_t{i} * kLanes);
  uint32_t c = 0;
  for (; c + U <= cols; c += U, p += size_t{U} * G * kLanes) {
#pragma GCC unroll 4
    for (uint32_t u = 0; u < U; ++u) {
      const FloatVector xc = splat(x[c + u]);
#pragma GCC unroll 8
      for (uint32_t i = 0; i < G; ++i) acc[u][i] += load(p + size_t{u * G + i} * kLanes) * xc;
    }
  }
  for (; c < cols; ++c, p += size_t{G} * kLanes) {
    const FloatVector xc = splat(x[c]);
#pragma GCC unroll 8
    for (uint32_t i = 0; i < G; ++i) acc[0][i] += load(p + size_t{i} * kLanes) * xc;
  }
#pragma GCC unroll 8
  for (uint32_t i = 0; i < G; ++i) {
    FloatVector sum = acc[0][i];
#pragma GCC unroll 4
    for (uint32_t u = 1; u < U; ++u) sum += acc[u][i];
    store(y + size_t{i} * kLanes, sum);
  }
}

inline void panel_matrix_vector(const float* panels, const float* bias, uint32_t padded_rows,
                                uint32_t cols, const float* x, float* y) {
  const uint32_t panel_count = padded_rows / kLanes;
  for (uint32_t first = 0; first < panel_count; first += kGroup) {
    const uint32_t group = panel_count - first < kGroup ? panel_count - first : kGroup;
    const float* p = panels + size_t{first} * kLanes * cols;
    const float* b = bias + size_t{first} * kLanes;
    float* out = y + size_t{first} * kLanes;
    switch (group) {
      case 1:
        panel_group<1>(p, b, cols, x, out);
        break;
      case 2:
        panel_group<2>(p, b, cols, x, out);
        break;
      case 3:
        panel_group<3>(p, b, cols, x, out);
        break;
      case 4:
        panel_group<4>(p, b, cols, x, out);
        break;
      case 5:
        panel_group<5>(p, b, cols, x, out);
        break;
      case 6:
        panel_group<6>(p, b, cols, x, out);
        break;
      case 7:
        panel_group<7>(p, b, cols, x, out);
        break;
      default:
        panel_group<kGroup>(p, b, cols, x, out);
        break;
    }
  }
}

}  // namespace flipnet::kernels::FLIPNET_KERNEL_NAMESPACE

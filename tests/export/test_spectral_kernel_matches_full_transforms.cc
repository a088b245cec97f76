// Section 3 of docs/policy-semantics.md: row 0 of irfft2(rfft2(X) K) (ortho) equals
// c2r_D(sum_t rfft_D(X[t]) G[t]) with the exporter's G, and the 1-D filter equals its taps, on
// random windows and kernels, to 1e-12.
#include <catch2/catch.hpp>

#include <cmath>

#include "tests/support/test_models.h"
#include "tools/export/reference_policy.h"
#include "tools/export/spectral_kernel.h"

namespace flipnet::tools {
namespace {

ModelSpec filter_spec(uint32_t l, uint32_t d, bool two_d, testing::Rng& rng) {
  ModelSpec s;
  s.architecture = blob::Architecture::kFlipNet;
  s.obs_len = l;
  s.obs_dim = d;
  s.filter = two_d ? blob::FilterKind::kSpectral2d : blob::FilterKind::kTemporalFir;
  s.kernel_rows = two_d ? l : l / 2 + 1;
  s.kernel_cols = two_d ? d / 2 + 1 : d;
  for (uint32_t i = 0; i < s.kernel_rows * s.kernel_cols; ++i)
    s.kernel.emplace_back(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
  return s;
}

std::vector<double> random_window(uint32_t l, uint32_t d, testing::Rng& rng) {
  std::vector<double> x(size_t{l} * d);
  for (double& v : x) v = rng.uniform(-2, 2);
  return x;
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::fmax(m, std::fabs(a[i] - b[i]));
  return m;
}

TEST_CASE("2-D: G reproduces row 0 of the full rfft2/irfft2, odd and even L and D") {
  testing::Rng rng(21);
  const std::pair<uint32_t, uint32_t> sizes[] = {{1, 1}, {1, 4},   {2, 2},  {3, 3}, {10, 10},
                                                 {9, 7}, {16, 17}, {8, 34}, {6, 9}, {5, 1}};
  for (const auto& [l, d] : sizes) {
    const ModelSpec s = filter_spec(l, d, true, rng);
    const std::vector<Complex> g = spectral_g(s.kernel, l, d);
    REQUIRE(g.size() == size_t{l} * (d / 2 + 1));
    for (int trial = 0; trial < 3; ++trial) {
      const std::vector<double> x = random_window(l, d, rng);
      INFO("L=" << l << " D=" << d);
      CHECK(max_abs_diff(apply_spectral_g(g, x, l, d), reference_filter(s, x)) < 1e-12);
    }
  }
}

TEST_CASE("1-D: the taps reproduce row 0 of the full rfft/irfft along time") {
  testing::Rng rng(22);
  const std::pair<uint32_t, uint32_t> sizes[] = {{1, 3}, {2, 2},  {3, 4}, {7, 5},
                                                 {8, 5}, {16, 3}, {15, 6}};
  for (const auto& [l, d] : sizes) {
    const ModelSpec s = filter_spec(l, d, false, rng);
    const std::vector<double> h = temporal_taps(s.kernel, l, d);
    for (int trial = 0; trial < 3; ++trial) {
      const std::vector<double> x = random_window(l, d, rng);
      INFO("L=" << l << " D=" << d);
      CHECK(max_abs_diff(apply_temporal_taps(h, x, l, d), reference_filter(s, x)) < 1e-12);
    }
  }
}

TEST_CASE("a unit kernel is the identity on row 0, in both forms") {
  testing::Rng rng(23);
  for (bool two_d : {true, false}) {
    ModelSpec s = filter_spec(6, 5, two_d, rng);
    for (auto& k : s.kernel) k = 1.0;
    const std::vector<double> x = random_window(6, 5, rng);
    const std::vector<double> row0(x.begin(), x.begin() + 5);
    CHECK(max_abs_diff(reference_filter(s, x), row0) < 1e-13);
  }
}

TEST_CASE("the imaginary part of the DC and Nyquist bins matters only as the transforms say") {
  // Even D: Im K[l, 0] for l != 0 changes y (it pairs with Y[-l]); it is not simply dropped.
  testing::Rng rng(24);
  ModelSpec s = filter_spec(4, 4, true, rng);
  const std::vector<double> x = random_window(4, 4, rng);
  const std::vector<double> before = reference_filter(s, x);
  s.kernel[1 * 3 + 0] += Complex(0, 0.7);
  const std::vector<double> after = reference_filter(s, x);
  CHECK(max_abs_diff(before, after) > 1e-3);
  CHECK(max_abs_diff(apply_spectral_g(spectral_g(s.kernel, 4, 4), x, 4, 4), after) < 1e-12);
}

}  // namespace
}  // namespace flipnet::tools

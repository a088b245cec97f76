// The double reference policy implements docs/policy-semantics.md: window order and padding,
// norm on padding rows, LipsNet with the Frobenius norm of the whole f Jacobian, output maps.
#include <catch2/catch.hpp>

#include <cmath>

#include "tests/support/test_models.h"
#include "tools/export/activation_math.h"
#include "tools/export/model_detection.h"
#include "tools/export/reference_policy.h"

namespace flipnet::tools {
namespace {

ModelSpec window_spec(blob::WindowOrder order, blob::WindowPad pad) {
  ModelSpec s;
  s.architecture = blob::Architecture::kFlipNet;
  s.obs_dim = 1;
  s.obs_len = 3;
  s.action_dim = 1;
  s.filter = blob::FilterKind::kSpectral2d;
  s.kernel.assign(3, 1.0);
  s.window_order = order;
  s.window_pad = pad;
  s.input_scale = {2.0};
  s.input_shift = {1.0};
  DenseSpec identity;
  identity.inputs = identity.outputs = 1;
  identity.weight = {1.0};
  identity.bias = {0.0};
  s.policy = {identity};
  return s;
}

TEST_CASE("window rows: oldest-first / newest-first, zeros / first padding, on network inputs") {
  using O = blob::WindowOrder;
  using P = blob::WindowPad;
  struct Case {
    O order;
    P pad;
    std::vector<double> after1, after2, after4;
  };
  // Observations 0, 1, 2, 3 -> network inputs (o + 1) * 2 = 2, 4, 6, 8.
  const Case cases[] = {
      {O::kOldestFirst, P::kZeros, {0, 0, 2}, {0, 2, 4}, {4, 6, 8}},
      {O::kNewestFirst, P::kZeros, {2, 0, 0}, {4, 2, 0}, {8, 6, 4}},
      {O::kOldestFirst, P::kFirst, {2, 2, 2}, {2, 2, 4}, {4, 6, 8}},
      {O::kNewestFirst, P::kFirst, {2, 2, 2}, {4, 2, 2}, {8, 6, 4}},
      // Short history: only the rows received, as FlipNet.py would be handed them.
      {O::kOldestFirst, P::kShortHistory, {2}, {2, 4}, {4, 6, 8}},
      {O::kNewestFirst, P::kShortHistory, {2}, {4, 2}, {8, 6, 4}},
  };
  for (const Case& c : cases) {
    const ModelSpec s = window_spec(c.order, c.pad);
    ReferencePolicy p(s);
    const std::vector<double> a = p.step({0.0});
    CHECK(p.window() == c.after1);
    CHECK(a[0] == Approx(c.after1[0]).margin(1e-12));  // unit kernel: row 0 passes through
    p.step({1.0});
    CHECK(p.window() == c.after2);
    p.step({2.0});
    p.step({3.0});
    CHECK(p.window() == c.after4);
    p.reset();
    p.step({5.0});
    CHECK(p.window()[c.order == O::kOldestFirst ? p.window().size() - 1 : 0] == 12.0);
  }
}

TEST_CASE("LayerNorm applies to zero padding rows too, giving its bias") {
  testing::Rng rng(51);
  ExportOptions o;
  o.activation = blob::Activation::kRelu;
  ModelSpec s = build_model_spec(testing::source_of(testing::flipnet_tensors(
                                     3, 4, {4}, 1, true, testing::TestNorm::kLayer, rng)),
                                 o, nullptr);
  for (auto& k : s.kernel) k = 1.0;  // identity filter: y = normalized row 0
  s.window_order = blob::WindowOrder::kNewestFirst;
  s.window_pad = blob::WindowPad::kZeros;
  ReferencePolicy p(s);
  p.step({1, 2, 3, 4});
  const std::vector<double> padded = reference_filter(s, std::vector<double>(12, 0.0));
  for (size_t i = 0; i < 4; ++i) CHECK(padded[i] == Approx(s.norm_bias[i]).margin(1e-12));
}

TEST_CASE("a short history is zero-filled after the norm, not given the LayerNorm bias") {
  testing::Rng rng(53);
  ExportOptions o;
  o.activation = blob::Activation::kRelu;
  const ModelSpec s = build_model_spec(testing::source_of(testing::flipnet_tensors(
                                           3, 4, {4}, 1, true, testing::TestNorm::kLayer, rng)),
                                       o, nullptr);
  const std::vector<double> row{1, -2, 3, 0.5};
  ModelSpec no_norm = s;
  no_norm.norm = NormSpec::kNone;
  // The one row, normalized by hand (biased variance, eps 1e-5), then two zero rows.
  double mean = 0, var = 0;
  for (double v : row) mean += v / 4;
  for (double v : row) var += (v - mean) * (v - mean) / 4;
  std::vector<double> window(12, 0.0);
  for (size_t i = 0; i < 4; ++i)
    window[i] = (row[i] - mean) / std::sqrt(var + 1e-5) * s.norm_weight[i] + s.norm_bias[i];
  const std::vector<double> normalized_then_zeros = reference_filter(no_norm, window);
  const std::vector<double> short_history = reference_filter(s, row);
  const std::vector<double> zero_rows = reference_filter(s, [&] {
    std::vector<double> w(12, 0.0);
    std::copy(row.begin(), row.end(), w.begin());
    return w;
  }());
  double differs = 0;
  for (size_t i = 0; i < 4; ++i) {
    CHECK(short_history[i] == Approx(normalized_then_zeros[i]).margin(1e-12));
    differs = std::fmax(differs, std::fabs(short_history[i] - zero_rows[i]));
  }
  CHECK(differs > 1e-3);  // zero network inputs would have become the bias
}

TEST_CASE("LipsNet: K f / (||J_f||_F + eps) with J_f by forward mode equals finite differences") {
  testing::Rng rng(52);
  ExportOptions o;
  o.activation = blob::Activation::kGelu;
  o.output_activation = blob::Activation::kTanh;
  const ModelSpec s = build_model_spec(
      testing::source_of(testing::lipsnet_tensors(3, {7, 5}, 2, true, {4}, false, rng)), o,
      nullptr);
  const std::vector<double> x{0.3, -0.7, 0.2};
  const MlpResult f = reference_mlp(s.policy, x, true);
  REQUIRE(f.jacobian.size() == 2 * 3);
  const double h = 1e-6;
  double frobenius = 0;
  for (size_t k = 0; k < 3; ++k) {
    std::vector<double> xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    const auto fp = reference_mlp(s.policy, xp, false).output;
    const auto fm = reference_mlp(s.policy, xm, false).output;
    for (size_t r = 0; r < 2; ++r) {
      const double numeric = (fp[r] - fm[r]) / (2 * h);
      CHECK(f.jacobian[r * 3 + k] == Approx(numeric).margin(1e-8));
      frobenius += numeric * numeric;
    }
  }
  frobenius = std::sqrt(frobenius);
  const double k = reference_mlp(s.k_net, x, false).output[0];
  const std::vector<double> y = reference_head(s, x);
  for (size_t r = 0; r < 2; ++r)
    CHECK(y[r] == Approx(k * f.output[r] / (frobenius + s.lips_eps)).epsilon(1e-7));
}

TEST_CASE("ReLU'(0) is 0 and softplus is linear above 20, as PyTorch") {
  CHECK(activation_derivative(blob::Activation::kRelu, 0.0) == 0.0);
  CHECK(activate(blob::Activation::kSoftplus, 25.0) == 25.0);
  CHECK(activate(blob::Activation::kSoftplus, 0.0) == Approx(std::log(2.0)));
  CHECK(activate(blob::Activation::kGelu, 1.0) == Approx(0.8413447460685429));
  CHECK(activate(blob::Activation::kSelu, -1.0) == Approx(-1.1113307378125628));
}

TEST_CASE("output maps: tanh, and limits (high - low)/2 tanh(y) + (high + low)/2") {
  ModelSpec s;
  s.output_map = blob::OutputMap::kTanh;
  CHECK(reference_output_map(s, {0.5})[0] == Approx(std::tanh(0.5)));
  s.output_map = blob::OutputMap::kLimits;
  s.action_low = {-1.0};
  s.action_high = {3.0};
  CHECK(reference_output_map(s, {0.5})[0] == Approx(2.0 * std::tanh(0.5) + 1.0));
}

}  // namespace
}  // namespace flipnet::tools

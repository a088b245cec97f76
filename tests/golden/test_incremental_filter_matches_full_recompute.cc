// The runtime's incremental 2-D filter (a ring of row spectra against the precomputed G) and its
// folded 1-D FIR against the exporter's plain reference, which rebuilds the whole window and
// runs the full rfft2/irfft2 (or rfft/irfft) by direct DFT in double at every step, over long
// random streams (a tenth as long under an emulator: stream_steps.h) with a reset in the middle.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "golden_case.h"
#include "stream_steps.h"
#include "tools/export/reference_policy.h"

using flipnet::blob::Activation;
using flipnet::blob::WindowOrder;
using flipnet::blob::WindowPad;
using flipnet::tools::FftFlag;

namespace {

struct StreamCase {
  const char* name;
  flipnet::tools::ExportOptions options;  // as the case's export_args in manifest.json
  int steps;
};

flipnet::tools::ExportOptions flip(FftFlag fft, Activation hidden, WindowOrder order, WindowPad pad,
                                   Activation output = Activation::kTanh, uint32_t obs_len = 0) {
  auto o = flipnet::testing::flipnet_options(fft, hidden, order, pad);
  o.output_activation = output;
  if (obs_len != 0) o.obs_len = obs_len;
  return o;
}

void check_stream(const StreamCase& sc) {
  INFO("case " << sc.name);
  const auto& options = sc.options;
  auto c = flipnet::testing::run_golden_case(sc.name, options);
  REQUIRE(c != nullptr);
  flipnet::tools::ReferencePolicy reference(c->exported.spec);
  const uint32_t d = c->opened.model().obs_dim, a = c->opened.model().action_dim;
  std::mt19937 rng(7);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::vector<float> obs(d), action(a);
  std::vector<double> obs64(d);
  double worst = 0.0;
  const int steps =
      static_cast<int>(flipnet::testing::stream_steps(static_cast<uint64_t>(sc.steps)));
  INFO(steps << " steps");
  for (int t = 0; t < steps; ++t) {
    if (t == steps / 2) {  // a reset must forget the whole history, padding included
      c->opened.policy().reset();
      reference.reset();
    }
    for (uint32_t i = 0; i < d; ++i) {
      obs[i] = normal(rng);
      obs64[i] = obs[i];
    }
    REQUIRE(c->opened.policy().step({obs.data(), obs.size()}, {action.data(), action.size()}).ok());
    const auto expected = reference.step(obs64);
    for (uint32_t i = 0; i < a; ++i) {
      worst = std::fmax(
          worst, std::fabs(action[i] - expected[i]) / std::fmax(1.0, std::fabs(expected[i])));
    }
  }
  INFO("worst relative error " << worst);
  CHECK(worst <= 1e-5);
}

}  // namespace

TEST_CASE("incremental 2-D filter equals the full rfft2/irfft2 over long streams", "[streaming]") {
  const StreamCase cases[] = {
      {"flip2d_L10_D10_relu",
       flip(FftFlag::k2d, Activation::kRelu, WindowOrder::kOldestFirst, WindowPad::kZeros), 4000},
      {"flip2d_L9_D7_leakyrelu_bn",
       flip(FftFlag::k2d, Activation::kLeakyRelu, WindowOrder::kNewestFirst, WindowPad::kFirst),
       4000},
      {"flip2d_L16_D17_elu_ln_long",
       flip(FftFlag::k2d, Activation::kElu, WindowOrder::kOldestFirst, WindowPad::kFirst,
            Activation::kIdentity),
       2000},
      {"flip2d_L5_D2_sigmoid_ln",
       flip(FftFlag::k2d, Activation::kSigmoid, WindowOrder::kNewestFirst, WindowPad::kZeros),
       4000},
      {"flip2d_L8_D348_gelu_ln_big",
       flip(FftFlag::k2d, Activation::kGelu, WindowOrder::kNewestFirst, WindowPad::kZeros), 60},
      {"window_2d_bn_L7_D4_oldest_short",
       flip(FftFlag::k2d, Activation::kElu, WindowOrder::kOldestFirst, WindowPad::kShortHistory,
            Activation::kIdentity),
       4000},
      {"window_2d_ln_L6_D5_newest_short",
       flip(FftFlag::k2d, Activation::kGelu, WindowOrder::kNewestFirst, WindowPad::kShortHistory),
       4000},
  };
  for (const auto& c : cases) check_stream(c);
}

TEST_CASE("folded 1-D filter equals the full rfft/irfft over long streams", "[streaming]") {
  const StreamCase cases[] = {
      {"flip1d_L8_D5_relu_long",
       flip(FftFlag::k1d, Activation::kRelu, WindowOrder::kOldestFirst, WindowPad::kZeros,
            Activation::kTanh, 8),
       4000},
      {"flip1d_L7_D6_tanh",
       flip(FftFlag::k1d, Activation::kTanh, WindowOrder::kNewestFirst, WindowPad::kFirst,
            Activation::kTanh, 7),
       4000},
      {"window_1d_L6_D3_oldest_short",
       flip(FftFlag::k1d, Activation::kTanh, WindowOrder::kOldestFirst, WindowPad::kShortHistory,
            Activation::kTanh, 6),
       4000},
  };
  for (const auto& c : cases) check_stream(c);
}

// Zero heap calls from the end of init through a million steps (a tenth under an emulator,
// stream_steps.h) with a reset every tenth of the stream, counted by the interposed allocator
// (tests/support/allocation_counter.cc), for models whose sizes are powers of two (obs_dim 4,
// hidden 256), odd (9, 348 = 4*3*29) and prime (7, 17), for short-history windows (both
// filters) and for LipsNet's Jacobian.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "golden_case.h"
#include "stream_steps.h"
#include "tests/support/allocation_counter.h"

using flipnet::blob::Activation;
using flipnet::blob::WindowOrder;
using flipnet::blob::WindowPad;
using flipnet::tools::ArchFlag;
using flipnet::tools::FftFlag;

namespace {

void check_allocation_free(const char* name, const flipnet::tools::ExportOptions& options,
                           uint64_t native_steps) {
  const uint64_t steps = flipnet::testing::stream_steps(native_steps);
  INFO("case " << name << ", " << steps << " steps");
  auto c = flipnet::testing::run_golden_case(name, options);
  REQUIRE(c != nullptr);
  const uint32_t d = c->opened.model().obs_dim, a = c->opened.model().action_dim;
  // A recorded-looking stream: a few hundred distinct rows cycled, prepared before counting.
  std::mt19937 rng(11);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::vector<float> rows(size_t{257} * d), action(a);
  for (float& v : rows) v = normal(rng);
  uint64_t failures = 0;
  double checksum = 0.0;

  flipnet::testing::AllocationCounter counter;
  for (uint64_t t = 0; t < steps; ++t) {
    if (t % (steps / 10) == steps / 10 - 1) c->opened.policy().reset();
    const float* obs = rows.data() + (t % 257) * d;
    failures += c->opened.policy().step({obs, d}, {action.data(), a}).ok() ? 0 : 1;
    checksum += action[0];
  }
  const size_t allocations = counter.stop();
  CHECK(allocations == 0);
  CHECK(failures == 0);
  CHECK(std::isfinite(checksum));
}

flipnet::tools::ExportOptions flip(Activation hidden, WindowOrder order, WindowPad pad,
                                   Activation output = Activation::kTanh) {
  auto o = flipnet::testing::flipnet_options(FftFlag::k2d, hidden, order, pad);
  o.output_activation = output;
  return o;
}

}  // namespace

TEST_CASE("the counter sees an allocation when one happens", "[allocation]") {
  flipnet::testing::AllocationCounter counter;
  auto* p = new std::vector<int>(100);
  delete p;
  CHECK(counter.stop() >= 1);
}

TEST_CASE("a million FlipNet steps allocate nothing, for every kind of FFT length",
          "[allocation]") {
  check_allocation_free("flip2d_L7_D4_linear",
                        flip(Activation::kIdentity, WindowOrder::kNewestFirst, WindowPad::kZeros,
                             Activation::kIdentity),
                        1000000);
  check_allocation_free("flip2d_L9_D7_leakyrelu_bn",
                        flip(Activation::kLeakyRelu, WindowOrder::kNewestFirst, WindowPad::kFirst),
                        1000000);
  check_allocation_free(
      "flip2d_L16_D17_elu_ln_long",
      flip(Activation::kElu, WindowOrder::kOldestFirst, WindowPad::kFirst, Activation::kIdentity),
      1000000);
  check_allocation_free(
      "flip2d_L6_D9_selu_bn",
      flip(Activation::kSelu, WindowOrder::kOldestFirst, WindowPad::kZeros, Activation::kSigmoid),
      1000000);
  check_allocation_free("window_2d_bn_L7_D4_oldest_short",
                        flip(Activation::kElu, WindowOrder::kOldestFirst, WindowPad::kShortHistory,
                             Activation::kIdentity),
                        1000000);
  // obs_dim 348 runs the Bluestein path; fewer steps keep the test short, same code path.
  check_allocation_free("flip2d_L8_D348_gelu_ln_big",
                        flip(Activation::kGelu, WindowOrder::kNewestFirst, WindowPad::kZeros),
                        200000);
}

TEST_CASE("a million steps of the 1-D filter, a wide MLP and LipsNet allocate nothing",
          "[allocation]") {
  auto fir = flipnet::testing::flipnet_options(FftFlag::k1d, Activation::kTanh,
                                               WindowOrder::kNewestFirst, WindowPad::kFirst);
  fir.obs_len = 7;
  check_allocation_free("flip1d_L7_D6_tanh", fir, 1000000);
  auto short_fir = flipnet::testing::flipnet_options(
      FftFlag::k1d, Activation::kTanh, WindowOrder::kOldestFirst, WindowPad::kShortHistory);
  short_fir.obs_len = 6;
  check_allocation_free("window_1d_L6_D3_oldest_short", short_fir, 1000000);

  flipnet::tools::ExportOptions mlp;
  mlp.arch = ArchFlag::kMlp;
  mlp.activation = Activation::kSilu;
  mlp.output_activation = Activation::kTanh;
  check_allocation_free("mlp_big_silu", mlp, 200000);

  flipnet::tools::ExportOptions lips;
  lips.arch = ArchFlag::kLipsNet;
  lips.activation = Activation::kGelu;
  lips.output_activation = Activation::kIdentity;
  lips.lips_eps = 1e-5;
  lips.k_activation = Activation::kTanh;
  lips.k_output_activation = Activation::kIdentity;
  lips.output_map = flipnet::blob::OutputMap::kTanh;
  check_allocation_free("lipsnet_local_identityK_gelu", lips, 1000000);
}

// Every inconsistent flag combination is a ToolError whose message names both sides.
#include <catch2/catch.hpp>

#include "tests/support/test_models.h"
#include "tools/common/number_text.h"
#include "tools/common/tool_error.h"
#include "tools/export/export_options.h"
#include "tools/export/exporter.h"
#include "tools/export/model_detection.h"

namespace flipnet::tools {
namespace {

using Catch::Matchers::Contains;
using testing::Rng;
using testing::TestNorm;

CheckpointSource flipnet(bool two_d = true, TestNorm norm = TestNorm::kNone) {
  Rng rng(41);
  return testing::source_of(testing::flipnet_tensors(4, 6, {8}, 2, two_d, norm, rng));
}

CheckpointSource mlp() {
  Rng rng(42);
  TensorMap m;
  testing::add_linear_chain(&m, "", {3, 8, 2}, rng);
  return testing::source_of(m);
}

CheckpointSource lipsnet() {
  Rng rng(43);
  return testing::source_of(testing::lipsnet_tensors(3, {8}, 2, false, {}, false, rng));
}

ExportOptions base() {
  ExportOptions o;
  o.activation = blob::Activation::kRelu;
  return o;
}

void expect_error(const CheckpointSource& src, const ExportOptions& o, const std::string& a,
                  const std::string& b) {
  INFO("expecting an error naming '" << a << "' and '" << b << "'");
  CHECK_THROWS_AS(build_model_spec(src, o, nullptr), ToolError);
  CHECK_THROWS_WITH(build_model_spec(src, o, nullptr), Contains(a) && Contains(b));
}

TEST_CASE("action limits come as a pair of equal length, low <= high, only with map limits") {
  ExportOptions o = base();
  o.action_low = std::vector<double>{-1, -1};
  expect_error(mlp(), o, "--action-low", "--action-high");
  o.action_low.reset();
  o.action_high = std::vector<double>{1, 1};
  expect_error(mlp(), o, "--action-high", "--action-low");
  o.action_low = std::vector<double>{-1};
  expect_error(mlp(), o, "--action-low has 1", "--action-high has 2");
  o.action_low = std::vector<double>{-1, 2};
  expect_error(mlp(), o, "--action-low", "above --action-high");
  o.action_low = std::vector<double>{-1, -1};
  o.output_map = blob::OutputMap::kNone;
  expect_error(mlp(), o, "--action-low/--action-high", "--output-map is none");
  o.output_map.reset();
  o.action_low = std::vector<double>{-1, -1, -1};
  o.action_high = std::vector<double>{1, 1, 1};
  expect_error(mlp(), o, "--action-low/--action-high", "action_dim 2");
}

TEST_CASE("output map limits without any limits") {
  ExportOptions o = base();
  o.output_map = blob::OutputMap::kLimits;
  expect_error(flipnet(), o, "--output-map limits", "--action-low");
}

TEST_CASE("FlipNet-only flags with an MLP or LipsNet, given or detected") {
  const char* flags[] = {"--fft", "--norm", "--window-order", "--window-pad", "--obs-len"};
  for (int i = 0; i < 5; ++i) {
    ExportOptions o = base();
    if (i == 0) o.fft = FftFlag::k2d;
    if (i == 1) o.norm = NormFlag::kLayer;
    if (i == 2) o.window_order = blob::WindowOrder::kNewestFirst;
    if (i == 3) o.window_pad = blob::WindowPad::kFirst;
    if (i == 4) o.obs_len = 4;
    expect_error(mlp(), o, flags[i], "detected as MLP");
    o.arch = ArchFlag::kMlp;
    expect_error(mlp(), o, flags[i], "--arch mlp");
    o.arch.reset();
    o.activation.reset();
    expect_error(lipsnet(), o, flags[i], "LipsNet");
  }
}

TEST_CASE("LipsNet-only flags with FlipNet or an MLP") {
  ExportOptions o = base();
  o.lips_eps = 1e-3;
  expect_error(flipnet(), o, "--lips-eps", "FlipNet");
  o.lips_eps.reset();
  o.k_activation = blob::Activation::kTanh;
  expect_error(mlp(), o, "--k-activation", "MLP");
  o.k_activation.reset();
  o.k_output_activation = blob::Activation::kTanh;
  o.arch = ArchFlag::kFlipNet;
  expect_error(flipnet(), o, "--k-output-activation", "--arch flipnet");
}

TEST_CASE("K activations with a global K, and a non-positive eps") {
  ExportOptions o;
  o.k_activation = blob::Activation::kRelu;
  expect_error(lipsnet(), o, "--k-activation", "global K");
  o.k_activation.reset();
  o.lips_eps = 0.0;
  expect_error(lipsnet(), o, "--lips-eps", "positive");
}

TEST_CASE("norm flag against the norm_layer keys, and with the 1-D filter") {
  ExportOptions o = base();
  o.norm = NormFlag::kBatch;
  expect_error(flipnet(true, TestNorm::kLayer), o, "--norm batch", "layer");
  o.norm = NormFlag::kLayer;
  expect_error(flipnet(true, TestNorm::kNone), o, "--norm layer", "no norm_layer");
  o.norm = NormFlag::kNone;
  expect_error(flipnet(true, TestNorm::kBatch), o, "--norm none", "running_mean");
  o.norm = NormFlag::kLayer;
  o.fft = FftFlag::k1d;
  expect_error(flipnet(false), o, "--norm layer", "--fft 1d");
  o.fft.reset();
  o.obs_len = 4;
  expect_error(flipnet(false), o, "--norm layer", "norm_layer");
}

TEST_CASE("fft and obs-len flags against the filter_kernel shape") {
  ExportOptions o = base();
  o.fft = FftFlag::k1d;
  expect_error(flipnet(true), o, "--fft 1d", "filter_kernel shape (4, 4, 2)");
  o.fft = FftFlag::k2d;
  o.obs_len = 5;
  expect_error(flipnet(true), o, "--obs-len 5", "obs_len 4");
}

TEST_CASE("observation scale and shift counts") {
  ExportOptions o = base();
  o.obs_scale = std::vector<double>{1, 2};
  expect_error(mlp(), o, "--obs-scale has 2", "obs_dim 3");
  o.obs_shift = std::vector<double>{1, 2, 3};
  expect_error(mlp(), o, "--obs-scale has 2", "--obs-shift has 3");
}

TEST_CASE("iteration-file flag without a GOPS run") {
  ExportOptions o = base();
  o.iteration_file = "apprfunc_10.pkl";
  CHECK_THROWS_WITH(export_from_source(mlp(), o),
                    Contains("--iteration-file") && Contains("safetensors"));
}

TEST_CASE("flag values are parsed strictly") {
  CHECK_THROWS_WITH(parse_arch_flag("cnn"), Contains("--arch") && Contains("flipnet|mlp"));
  CHECK_THROWS_WITH(parse_number_list("1,x,3", "--obs-scale"),
                    Contains("--obs-scale: 'x' is not a finite number (item 2 of '1,x,3')"));
  CHECK_THROWS_WITH(parse_number_list("1,,3", "--action-low"), Contains("--action-low"));
  CHECK_THROWS_WITH(parse_number("nan", "--lips-eps"), Contains("--lips-eps"));
  CHECK_THROWS_WITH(parse_count("-3", "--obs-len", 1, UINT32_MAX), Contains("--obs-len"));
  CHECK_THROWS_WITH(parse_count("0", "--obs-len", 1, UINT32_MAX),
                    Contains("--obs-len: 0 is out of range (1 to"));
  CHECK(parse_number_list("1, -2.5e-1,3", "--x") == std::vector<double>{1, -0.25, 3});
}

}  // namespace
}  // namespace flipnet::tools

// Architecture, prefix, norm and filter mode come from the key names and shapes; ambiguous
// checkpoints are refused with the candidates named.
#include <catch2/catch.hpp>

#include "tests/support/test_models.h"
#include "tools/common/tool_error.h"
#include "tools/export/key_layout.h"
#include "tools/export/model_detection.h"

namespace flipnet::tools {
namespace {

using Catch::Matchers::Contains;
using testing::Rng;
using testing::source_of;
using testing::TestNorm;

ModelSpec build(TensorMap map, ExportOptions o = {}, std::vector<std::string>* warnings = nullptr) {
  if (!o.activation) o.activation = blob::Activation::kGelu;
  return build_model_spec(source_of(std::move(map)), o, warnings);
}

TEST_CASE("FlipNet 2-D without norm: arch, obs_len from the kernel, tanh output default") {
  Rng rng(1);
  const ModelSpec s =
      build(testing::flipnet_tensors(6, 5, {16, 16}, 2, true, TestNorm::kNone, rng));
  CHECK(s.architecture == blob::Architecture::kFlipNet);
  CHECK(s.filter == blob::FilterKind::kSpectral2d);
  CHECK(s.obs_len == 6);
  CHECK(s.obs_dim == 5);
  CHECK(s.action_dim == 2);
  CHECK(s.norm == NormSpec::kNone);
  REQUIRE(s.policy.size() == 3);
  CHECK(s.policy[0].activation == blob::Activation::kGelu);
  CHECK(s.policy[2].activation == blob::Activation::kTanh);
  CHECK(s.output_map == blob::OutputMap::kNone);
}

TEST_CASE("FlipNet window: gymnasium FrameStackObservation's defaults, with a warning") {
  Rng rng(14);
  const TensorMap map = testing::flipnet_tensors(4, 3, {8}, 1, true, TestNorm::kNone, rng);
  std::vector<std::string> warnings;
  const ModelSpec s = build(map, {}, &warnings);
  // gymnasium.wrappers.FrameStackObservation: rows oldest first, padding_type="reset".
  CHECK(s.window_order == blob::WindowOrder::kOldestFirst);
  CHECK(s.window_pad == blob::WindowPad::kFirst);
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Contains("--window-order and --window-pad not given") &&
                              Contains("--window-order oldest-first --window-pad first"));

  ExportOptions o;
  o.window_order = blob::WindowOrder::kNewestFirst;
  warnings.clear();
  CHECK(build(map, o, &warnings).window_pad == blob::WindowPad::kFirst);
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Contains("--window-pad not given"));

  o.window_pad = blob::WindowPad::kShortHistory;
  warnings.clear();
  const ModelSpec given = build(map, o, &warnings);
  CHECK(given.window_order == blob::WindowOrder::kNewestFirst);
  CHECK(given.window_pad == blob::WindowPad::kShortHistory);
  CHECK(warnings.empty());
}

TEST_CASE("FlipNet norm: running_mean means batch, weight/bias alone means layer") {
  Rng rng(2);
  CHECK(build(testing::flipnet_tensors(4, 6, {8}, 1, true, TestNorm::kLayer, rng)).norm ==
        NormSpec::kLayerNorm);
  CHECK(build(testing::flipnet_tensors(4, 6, {8}, 1, true, TestNorm::kBatch, rng)).norm ==
        NormSpec::kBatchNorm);
}

TEST_CASE("FlipNet 1-D: obs_len is ambiguous between 2k-2 and 2k-1 until --obs-len") {
  Rng rng(3);
  const TensorMap map = testing::flipnet_tensors(7, 5, {8}, 2, false, TestNorm::kNone, rng);
  CHECK_THROWS_WITH(build(map), Contains("pass --obs-len") && Contains("obs_len 6 or 7"));
  ExportOptions o;
  o.obs_len = 7;
  const ModelSpec s = build(map, o);
  CHECK(s.filter == blob::FilterKind::kTemporalFir);
  CHECK(s.obs_len == 7);
  o.obs_len = 9;
  CHECK_THROWS_WITH(build(map, o), Contains("--obs-len 9") && Contains("5 rows"));
}

TEST_CASE("FlipNet kernel shape that fits both transforms (obs_dim 2) needs --fft") {
  Rng rng(4);
  const TensorMap map = testing::flipnet_tensors(4, 2, {8}, 1, true, TestNorm::kNone, rng);
  CHECK_THROWS_WITH(build(map), Contains("fits both") && Contains("--fft"));
  ExportOptions o;
  o.fft = FftFlag::k2d;
  CHECK(build(map, o).obs_len == 4);
  o.fft = FftFlag::k1d;
  o.obs_len = 6;  // 6//2+1 = 4 rows
  CHECK(build(map, o).filter == blob::FilterKind::kTemporalFir);
}

TEST_CASE("FlipNet prefix is found, and needs an activation: FlipNet.py has no default") {
  Rng rng(5);
  const TensorMap map =
      testing::flipnet_tensors(3, 4, {8}, 1, true, TestNorm::kNone, rng, "model.actor.");
  CHECK(build(map).source.prefix == "model.actor.");
  CHECK_THROWS_WITH(build_model_spec(source_of(map), {}, nullptr),
                    Contains("--activation") && Contains("FlipNet.py has no default"));
}

TEST_CASE("Public LipsNet: f_net/k_net, global and local K, relu/identity/tanh defaults, no map") {
  Rng rng(6);
  ExportOptions none;
  const ModelSpec g = build_model_spec(
      source_of(testing::lipsnet_tensors(4, {16}, 2, false, {}, false, rng)), none, nullptr);
  CHECK(g.architecture == blob::Architecture::kLipsNet);
  CHECK(g.lipschitz_k == blob::LipschitzK::kGlobal);
  CHECK(g.policy[0].activation == blob::Activation::kRelu);
  CHECK(g.policy[1].activation == blob::Activation::kIdentity);
  CHECK(g.lips_eps == 1e-4);
  CHECK(g.output_map == blob::OutputMap::kNone);  // squash_action is not in the state dict
  const ModelSpec l = build_model_spec(
      source_of(testing::lipsnet_tensors(4, {16}, 2, true, {8, 8}, false, rng)), none, nullptr);
  CHECK(l.lipschitz_k == blob::LipschitzK::kLocal);
  REQUIRE(l.k_net.size() == 3);
  CHECK(l.k_net[0].activation == blob::Activation::kTanh);
  CHECK(l.k_net[2].activation == blob::Activation::kIdentity);
}

TEST_CASE("GOPS LipsNet under policy. beside q networks: tanh/softplus K, limits") {
  Rng rng(7);
  TensorMap map = testing::lipsnet_tensors(3, {8}, 1, true, {6}, true, rng, "policy.");
  testing::add_linear_chain(&map, "q.q.", {4, 8, 1}, rng);
  testing::add_linear_chain(&map, "policy_target.pi.mlp.", {3, 8, 1}, rng);
  map["log_alpha"] = testing::constant_tensor({}, 0.0);
  const ModelSpec s = build(map);
  CHECK(s.source.prefix == "policy.");
  CHECK(s.architecture == blob::Architecture::kLipsNet);
  CHECK(s.k_net.back().activation == blob::Activation::kSoftplus);
  CHECK(s.k_net.front().activation == blob::Activation::kTanh);
  CHECK(s.output_map == blob::OutputMap::kLimits);
  CHECK(s.action_high == std::vector<double>{2.0});
}

TEST_CASE("GOPS DetermPolicy MLP: prefix policy., target and q networks skipped, limits map") {
  Rng rng(8);
  TensorMap map = testing::gops_mlp_tensors(3, {64, 64}, 1, rng);
  testing::add_linear_chain(&map, "q.q.", {4, 64, 1}, rng);
  testing::add_linear_chain(&map, "q_target.q.", {4, 64, 1}, rng);
  TensorMap target = testing::gops_mlp_tensors(3, {64, 64}, 1, rng, "policy_target.");
  map.insert(target.begin(), target.end());
  ExportOptions o;
  o.activation = blob::Activation::kRelu;
  const ModelSpec s = build_model_spec(source_of(map), o, nullptr);
  CHECK(s.source.prefix == "policy.");
  CHECK(s.source_architecture == blob::SourceArchitecture::kMlp);
  CHECK(s.output_map == blob::OutputMap::kLimits);
  CHECK(s.action_low == std::vector<double>{-2.0});
  CHECK(s.policy.back().activation == blob::Activation::kIdentity);
}

TEST_CASE("Plain and spectrally normalized MLPs") {
  Rng rng(9);
  TensorMap plain;
  testing::add_linear_chain(&plain, "", {3, 8, 2}, rng);
  CHECK(build(plain).architecture == blob::Architecture::kMlp);
  CHECK(build(plain).output_map == blob::OutputMap::kNone);

  TensorMap sn;
  testing::add_linear_chain(&sn, "net.", {3, 8, 2}, rng);
  for (const char* layer : {"net.0", "net.2"}) {
    const Tensor w = sn[std::string(layer) + ".weight"];
    sn.erase(std::string(layer) + ".weight");
    sn[std::string(layer) + ".weight_orig"] = w;
    sn[std::string(layer) + ".weight_u"] = testing::random_tensor({w.shape[0]}, rng);
    sn[std::string(layer) + ".weight_v"] = testing::random_tensor({w.shape[1]}, rng);
  }
  const ModelSpec s = build(sn);
  CHECK(s.source_architecture == blob::SourceArchitecture::kSpectralNormMlp);
  CHECK(s.architecture == blob::Architecture::kMlp);
  CHECK(s.source.prefix == "net.");
  ExportOptions o;
  o.arch = ArchFlag::kMlp;
  CHECK_THROWS_WITH(build(sn, o), Contains("--arch mlp") && Contains("spectrally normalized"));
  o.arch = ArchFlag::kMlpSn;
  CHECK(build(sn, o).policy.size() == 2);
}

TEST_CASE("Two candidate networks are refused with both named: --prefix picks one") {
  Rng rng(10);
  TensorMap map;
  testing::add_linear_chain(&map, "actor_a.", {3, 8, 2}, rng);
  testing::add_linear_chain(&map, "actor_b.", {3, 8, 2}, rng);
  CHECK_THROWS_WITH(build(map), Contains("several") && Contains("'actor_a.'") &&
                                    Contains("'actor_b.'") && Contains("--prefix"));
  ExportOptions o;
  o.prefix = "actor_b.";
  CHECK(build(map, o).source.prefix == "actor_b.");
  TensorMap top;
  testing::add_linear_chain(&top, "", {3, 8, 2}, rng);
  top.insert(map.begin(), map.end());
  o.prefix = "";
  CHECK(build(top, o).source.prefix.empty());
  o.prefix = "nothing.";
  CHECK_THROWS_WITH(build(map, o), Contains("no known policy layout") && Contains("nothing."));
}

TEST_CASE("an arch flag that does not match the keys names what the checkpoint holds") {
  Rng rng(11);
  ExportOptions o;
  o.arch = ArchFlag::kLipsNet;
  CHECK_THROWS_WITH(build(testing::flipnet_tensors(3, 4, {8}, 1, true, TestNorm::kNone, rng), o),
                    Contains("--arch lipsnet") && Contains("FlipNet"));
}

TEST_CASE("Layers the runtime cannot run are refused, naming the key") {
  Rng rng(12);
  TensorMap odd;
  testing::add_linear_chain(&odd, "", {3, 8, 2}, rng);
  odd["3.weight"] = testing::random_tensor({2, 2}, rng);
  CHECK_THROWS_WITH(build(odd), Contains("module 3"));

  TensorMap bn;
  testing::add_linear_chain(&bn, "", {3, 8, 2}, rng);
  bn["1.running_mean"] = testing::random_tensor({8}, rng);
  CHECK_THROWS_WITH(build(bn), Contains("'1.running_mean'") && Contains("nn.Linear"));

  TensorMap deep;
  testing::add_linear_chain(&deep, "", std::vector<int>(18, 4), rng);
  CHECK_THROWS_WITH(build(deep), Contains("17 layers") && Contains("at most 16"));

  TensorMap nan;
  testing::add_linear_chain(&nan, "", {3, 4, 2}, rng);
  nan["2.weight"].values[3] = std::nan("");
  CHECK_THROWS_WITH(build(nan), Contains("'2.weight'") && Contains("non-finite"));
  nan["2.weight"].values[3] = 1e39;
  CHECK_THROWS_WITH(build(nan), Contains("'2.weight'") && Contains("overflows float32"));

  TensorMap chain;
  testing::add_linear_chain(&chain, "", {3, 4, 2}, rng);
  chain["2.weight"] = testing::random_tensor({2, 5}, rng);
  CHECK_THROWS_WITH(build(chain), Contains("takes 5 inputs"));
}

TEST_CASE("Keys under the prefix that the layout does not use are reported") {
  Rng rng(13);
  TensorMap map = testing::flipnet_tensors(3, 4, {8}, 1, true, TestNorm::kNone, rng);
  map["lambda_extra"] = testing::constant_tensor({}, 1.0);
  std::vector<std::string> warnings;
  ExportOptions o;  // the window given, so the only warning is about the keys
  o.window_order = blob::WindowOrder::kOldestFirst;
  o.window_pad = blob::WindowPad::kFirst;
  build(map, o, &warnings);
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Contains("lambda_extra"));
}

}  // namespace
}  // namespace flipnet::tools

// End to end: every architecture variant is exported, the runtime (BlobView, prepare_model,
// Policy) steps it through 3 * obs_len + 5 random observations, and each action matches the
// exporter's double reference policy within the blob's self-test tolerance.
#include <catch2/catch.hpp>

#include <cmath>

#include "runtime/blob_view.h"
#include "runtime/model.h"
#include "runtime/policy.h"
#include "tests/support/test_models.h"
#include "tools/common/aligned_bytes.h"
#include "tools/export/exporter.h"
#include "tools/export/reference_policy.h"

namespace flipnet::tools {
namespace {

using testing::Rng;
using testing::TestNorm;

void check_runtime_against_reference(const CheckpointSource& source, const ExportOptions& options) {
  const ExportResult r = export_from_source(source, options);
  AlignedBytes bytes(r.blob);
  BlobView view;
  REQUIRE(BlobView::open(bytes.span(), &view).ok());
  Model model;
  REQUIRE(prepare_model(view, &model).ok());
  AlignedBytes arena(Policy::arena_bytes(model));
  Policy policy;
  REQUIRE(policy.init(model, arena.mutable_span()).ok());
  float worst = -1;
  REQUIRE(policy.run_self_test(&worst).ok());
  CHECK(worst >= 0.0f);
  CHECK(worst <= 1e-4f);

  ReferencePolicy reference(r.spec);
  Rng rng(99);
  const uint32_t steps = 3 * r.spec.obs_len + 5;
  std::vector<float> obs(r.spec.obs_dim), action(r.spec.action_dim);
  for (uint32_t t = 0; t < steps; ++t) {
    std::vector<double> o(r.spec.obs_dim);
    for (uint32_t i = 0; i < r.spec.obs_dim; ++i) {
      obs[i] = static_cast<float>(rng.uniform(-1.5, 1.5));
      o[i] = obs[i];
    }
    REQUIRE(policy.step({obs.data(), obs.size()}, {action.data(), action.size()}).ok());
    const std::vector<double> expected = reference.step(o);
    for (uint32_t i = 0; i < r.spec.action_dim; ++i) {
      INFO("step " << t << " action " << i);
      CHECK(std::fabs(action[i] - expected[i]) <= 1e-4 * std::fmax(1.0, std::fabs(expected[i])));
    }
  }
}

ExportOptions with(blob::Activation hidden) {
  ExportOptions o;
  o.activation = hidden;
  return o;
}

TEST_CASE("FlipNet 2-D: every norm, window order and padding") {
  for (TestNorm norm : {TestNorm::kNone, TestNorm::kLayer, TestNorm::kBatch}) {
    for (auto order : {blob::WindowOrder::kOldestFirst, blob::WindowOrder::kNewestFirst}) {
      for (auto pad :
           {blob::WindowPad::kZeros, blob::WindowPad::kFirst, blob::WindowPad::kShortHistory}) {
        Rng rng(71);
        ExportOptions o = with(blob::Activation::kGelu);
        o.window_order = order;
        o.window_pad = pad;
        INFO("norm " << static_cast<int>(norm) << " order " << static_cast<int>(order) << " pad "
                     << static_cast<int>(pad));
        check_runtime_against_reference(
            testing::source_of(testing::flipnet_tensors(5, 6, {16, 16}, 2, true, norm, rng)), o);
      }
    }
  }
}

TEST_CASE("FlipNet 2-D: odd obs_dim and odd window, obs scale, limits") {
  Rng rng(72);
  ExportOptions o = with(blob::Activation::kElu);
  o.obs_scale = std::vector<double>{0.5, 1, 2, 1, 1, 0.25, 1};
  o.obs_shift = std::vector<double>{0, 1, 0, 0, -1, 0, 0};
  o.action_low = std::vector<double>{-1, 0};
  o.action_high = std::vector<double>{1, 4};
  check_runtime_against_reference(
      testing::source_of(testing::flipnet_tensors(7, 7, {12}, 2, true, TestNorm::kLayer, rng)), o);
}

TEST_CASE("FlipNet 1-D: even and odd window lengths") {
  for (uint32_t l : {6u, 7u}) {
    Rng rng(73);
    ExportOptions o = with(blob::Activation::kSilu);
    o.obs_len = l;
    o.window_order = blob::WindowOrder::kNewestFirst;
    check_runtime_against_reference(
        testing::source_of(testing::flipnet_tensors(l, 5, {10}, 3, false, TestNorm::kNone, rng)),
        o);
  }
}

TEST_CASE("FlipNet 1-D: every window order and padding") {
  for (auto order : {blob::WindowOrder::kOldestFirst, blob::WindowOrder::kNewestFirst}) {
    for (auto pad :
         {blob::WindowPad::kZeros, blob::WindowPad::kFirst, blob::WindowPad::kShortHistory}) {
      Rng rng(75);
      ExportOptions o = with(blob::Activation::kElu);
      o.obs_len = 5;
      o.window_order = order;
      o.window_pad = pad;
      INFO("order " << static_cast<int>(order) << " pad " << static_cast<int>(pad));
      check_runtime_against_reference(
          testing::source_of(testing::flipnet_tensors(5, 4, {8}, 2, false, TestNorm::kNone, rng)),
          o);
    }
  }
}

TEST_CASE("LipsNet: global and local K, public and GOPS layouts") {
  for (bool gops : {false, true}) {
    for (bool local : {false, true}) {
      Rng rng(74);
      ExportOptions o = with(blob::Activation::kTanh);
      INFO("gops " << gops << " local " << local);
      check_runtime_against_reference(
          testing::source_of(testing::lipsnet_tensors(4, {16, 16}, 2, local, {8}, gops, rng,
                                                      gops ? "policy." : "")),
          o);
    }
  }
}

TEST_CASE("MLPs: GOPS DetermPolicy and spectrally normalized") {
  Rng rng(75);
  check_runtime_against_reference(
      testing::source_of(testing::gops_mlp_tensors(5, {32, 32}, 2, rng)),
      with(blob::Activation::kRelu));
  TensorMap sn;
  testing::add_linear_chain(&sn, "", {3, 8, 2}, rng);
  const Tensor w = sn["0.weight"];
  sn.erase("0.weight");
  sn["0.weight_orig"] = w;
  sn["0.weight_u"] = testing::random_tensor({8}, rng);
  sn["0.weight_v"] = testing::random_tensor({3}, rng);
  check_runtime_against_reference(testing::source_of(sn), with(blob::Activation::kLeakyRelu));
}

}  // namespace
}  // namespace flipnet::tools

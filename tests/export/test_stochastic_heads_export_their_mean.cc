// Stochastic actors export their deterministic action, the mean (GOPS StochaPolicy mlp_shared,
// mlp_separated and parameter; key-named mean/log_std heads; a plain MLP with
// --stochastic-head mean), squashed as the algorithm's mode() does; where the squash is unknown
// or the runtime cannot compute it, the error names the flag to pass. Actions against PyTorch.
#include <catch2/catch.hpp>

#include "tools/common/tool_error.h"
#include "torch_fixtures.h"

namespace flipnet::tools {
namespace {

using Catch::Contains;
using testing::export_torch_fixture;

TEST_CASE("GOPS StochaPolicy mlp_shared with TanhGaussDistribution: mean rows, limits map") {
  const ExportResult r = export_torch_fixture("gops_dsac_mlp_shared");
  CHECK(r.spec.action_dim == 2);
  CHECK(r.spec.output_map == blob::OutputMap::kLimits);
  REQUIRE(r.notes.size() == 2);
  CHECK_THAT(r.notes[1], Contains("stochastic head: exported the mean: the first 2 of the 4 "
                                  "outputs of 'policy.policy.4'") &&
                             Contains("TanhGaussDistribution.mode()"));
  testing::check_actions_match_pytorch(r, "gops_dsac_mlp_shared");
}

TEST_CASE("GOPS StochaPolicy parameter: the mean network, limits map") {
  const ExportResult r = export_torch_fixture("gops_sac_parameter");
  CHECK(r.spec.output_map == blob::OutputMap::kLimits);
  CHECK_THAT(r.spec.source.stochastic_head, Contains("the mean network 'policy.mean.'"));
  testing::check_actions_match_pytorch(r, "gops_sac_parameter");
}

TEST_CASE("GaussDistribution clamps: refused unless --output-map none asks for the mean") {
  CHECK_THROWS_WITH(
      export_torch_fixture("gops_sac_mlp_separated"),
      Contains("GaussDistribution.mode() clamps the mean") && Contains("pass --output-map none"));
  ExportOptions o;
  o.output_map = blob::OutputMap::kNone;
  const ExportResult r = export_torch_fixture("gops_sac_mlp_separated", o);
  REQUIRE(r.warnings.size() == 1);
  CHECK_THAT(r.warnings[0], Contains("which the exported policy does not"));
  testing::check_actions_match_pytorch(r, "gops_sac_mlp_separated");
}

TEST_CASE("a mean/log_std state dict without config needs the squash named") {
  ExportOptions o;
  o.activation = blob::Activation::kElu;
  CHECK_THROWS_WITH(export_torch_fixture("mean_log_std_state_dict.pt", o),
                    Contains("a Gaussian policy's squash is not stored") &&
                        Contains("--output-map limits") && Contains("--output-map none"));
  o.output_map = blob::OutputMap::kNone;
  const ExportResult r = export_torch_fixture("mean_log_std_state_dict.pt", o);
  CHECK(r.spec.action_dim == 2);
  testing::check_actions_match_pytorch(r, "mean_log_std_state_dict.pt");
}

TEST_CASE("a plain MLP with 2 * action_dim outputs: --stochastic-head mean keeps the first half") {
  ExportOptions o;
  o.activation = blob::Activation::kTanh;
  CHECK(export_torch_fixture("mlp_mean_and_log_std_outputs.pt", o).spec.action_dim == 4);
  o.stochastic_head_mean = true;
  const ExportResult r = export_torch_fixture("mlp_mean_and_log_std_outputs.pt", o);
  CHECK(r.spec.action_dim == 2);
  testing::check_actions_match_pytorch(r, "mlp_mean_and_log_std_outputs.pt");
  // An odd output count is not a mean and log-std.
  ExportOptions odd;
  odd.stochastic_head_mean = true;
  CHECK_THROWS_WITH(export_torch_fixture("mixed_activations_module.pt", odd),
                    Contains("layer '6' gives 3 outputs, an odd number"));
  odd.stochastic_head_mean = true;
  odd.arch = ArchFlag::kFlipNet;
  CHECK_THROWS_WITH(export_torch_fixture("flipnet_module.pt", odd),
                    Contains("--stochastic-head applies only to MLP policies"));
}

}  // namespace
}  // namespace flipnet::tools

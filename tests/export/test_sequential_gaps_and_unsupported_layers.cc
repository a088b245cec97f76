// nn.Sequential chains as PyTorch writes them: Dropout between the layers only shifts the Linear
// indices (0, 3, 6) and exports; a module with parameters that is not a Linear (PReLU,
// BatchNorm) is named with its key; what a state dict cannot tell (a parameter-free module
// before the first Linear) is refused, saying how to save a readable file.
#include <catch2/catch.hpp>

#include "tools/common/tool_error.h"
#include "torch_fixtures.h"

namespace flipnet::tools {
namespace {

using Catch::Contains;
using testing::export_torch_fixture;

TEST_CASE("Dropout between Linear layers (indices 0, 3, 6) exports and matches PyTorch") {
  ExportOptions o;
  o.activation = blob::Activation::kRelu;
  const ExportResult r = export_torch_fixture("dropout_mlp_state_dict.pt", o);
  REQUIRE(r.spec.policy.size() == 3);
  CHECK(r.spec.policy[1].source == "3");
  CHECK(r.spec.policy[2].source == "6");
  CHECK(r.warnings.empty());
  testing::check_actions_match_pytorch(r, "dropout_mlp_state_dict.pt");
}

TEST_CASE("PReLU and BatchNorm inside the Sequential are named, with their key") {
  ExportOptions o;
  o.activation = blob::Activation::kRelu;
  CHECK_THROWS_WITH(export_torch_fixture("prelu_state_dict.pt", o),
                    Contains("PReLU at 1 (key '1.weight') is not supported"));
  CHECK_THROWS_WITH(export_torch_fixture("prelu_per_channel_state_dict.pt", o),
                    Contains("PReLU at 1 (key '1.weight') is not supported"));
  CHECK_THROWS_WITH(export_torch_fixture("batchnorm_in_mlp_state_dict.pt", o),
                    Contains("BatchNorm at 1 (key '1.running_mean') is not supported"));
}

TEST_CASE("a state dict whose first Linear is not module 0 is refused, saying why") {
  ExportOptions o;
  o.activation = blob::Activation::kRelu;
  CHECK_THROWS_WITH(
      export_torch_fixture("leading_dropout_state_dict.pt", o),
      Contains("the first nn.Linear under '' is module 1, not 0") && Contains("torch.save(model)"));
}

}  // namespace
}  // namespace flipnet::tools

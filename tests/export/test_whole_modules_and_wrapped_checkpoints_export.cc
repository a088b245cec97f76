// Checkpoints as users save them export and give PyTorch's actions: torch.save(model) of an
// nn.Sequential (protocols 1, 2, 4), of FlipNet and of a GOPS-like DetermPolicy, with the
// activations read from the module classes; and training checkpoints that wrap the state dict.
#include <catch2/catch.hpp>

#include "tools/common/tool_error.h"
#include "torch_fixtures.h"

namespace flipnet::tools {
namespace {

using blob::Activation;
using Catch::Contains;
using testing::export_torch_fixture;

TEST_CASE("whole nn.Sequential with Dropout: activations from its classes, in every protocol") {
  for (const char* name : {"dropout_mlp_module.pt", "dropout_mlp_module_protocol1.pt",
                           "dropout_mlp_module_protocol4.pt"}) {
    INFO(name);
    const ExportResult r = export_torch_fixture(name);  // no --activation needed
    REQUIRE(r.spec.policy.size() == 3);
    CHECK(r.spec.policy[0].activation == Activation::kRelu);
    CHECK(r.spec.policy[1].activation == Activation::kRelu);
    CHECK(r.spec.policy[2].activation == Activation::kIdentity);
    CHECK(r.spec.source.entry == "whole module (torch.nn.modules.container Sequential)");
    CHECK(r.warnings.empty());
    testing::check_actions_match_pytorch(r, name);
  }
}

TEST_CASE("whole module: per-layer activations and a leading Dropout come from the classes") {
  const ExportResult r = export_torch_fixture("mixed_activations_module.pt");
  REQUIRE(r.spec.policy.size() == 3);
  CHECK(r.spec.policy[0].activation == Activation::kLeakyRelu);
  CHECK(r.spec.policy[1].activation == Activation::kTanh);
  CHECK(r.spec.policy[2].activation == Activation::kSigmoid);
  testing::check_actions_match_pytorch(r, "mixed_activations_module.pt");
  // A flag overrides the classes, with a warning naming both.
  ExportOptions o;
  o.activation = Activation::kRelu;
  const ExportResult overridden = export_torch_fixture("mixed_activations_module.pt", o);
  REQUIRE(overridden.warnings.size() == 1);
  CHECK_THAT(overridden.warnings[0],
             Contains("--activation relu overrides the module classes") && Contains("leaky_relu"));
  CHECK(overridden.spec.policy[1].activation == Activation::kRelu);
}

TEST_CASE("whole module: what the runtime does not compute is refused, naming the module") {
  CHECK_THROWS_WITH(export_torch_fixture("leaky_relu_0_2_module.pt"),
                    Contains("module '1' (torch.nn.modules.activation LeakyReLU) has "
                             "negative_slope 0.2; the runtime computes negative_slope 0.01"));
  CHECK_THROWS_WITH(export_torch_fixture("gelu_tanh_module.pt"),
                    Contains("approximate='tanh'") && Contains("exact erf GELU"));
  CHECK_THROWS_WITH(export_torch_fixture("module_with_numpy_attribute.pt"),
                    Contains("pickle GLOBAL 'numpy.core.multiarray _reconstruct' is not allowed"));
}

TEST_CASE("whole FlipNet module exports as its state dict with --activation gelu does") {
  // Neither file records how its window was filled, so both name it (else a warning says so).
  ExportOptions window;
  window.window_order = blob::WindowOrder::kOldestFirst;
  window.window_pad = blob::WindowPad::kFirst;
  ExportOptions o = window;
  o.activation = Activation::kGelu;
  const ExportResult from_state_dict = export_torch_fixture("flipnet_state_dict.pt", o);
  const ExportResult from_module = export_torch_fixture("flipnet_module.pt", window);
  CHECK(from_module.warnings.empty());
  CHECK(from_module.spec.source.entry == "whole module (flipnet_torch FlipNet)");
  REQUIRE(from_module.spec.policy.size() == from_state_dict.spec.policy.size());
  for (size_t i = 0; i < from_module.spec.policy.size(); ++i) {
    CHECK(from_module.spec.policy[i].activation == from_state_dict.spec.policy[i].activation);
    CHECK(from_module.spec.policy[i].weight == from_state_dict.spec.policy[i].weight);
    CHECK(from_module.spec.policy[i].bias == from_state_dict.spec.policy[i].bias);
  }
  CHECK(from_module.spec.policy.back().activation == Activation::kTanh);
  CHECK(from_module.spec.kernel == from_state_dict.spec.kernel);
  CHECK(from_module.spec.norm == NormSpec::kLayerNorm);
  CHECK(from_module.spec.norm_weight == from_state_dict.spec.norm_weight);
}

TEST_CASE("whole GOPS-like DetermPolicy module: limits map, activations from its classes") {
  const ExportResult r = export_torch_fixture("gops_determ_policy_module.pt");
  CHECK(r.spec.output_map == blob::OutputMap::kLimits);
  CHECK(r.spec.policy[0].activation == Activation::kRelu);
  CHECK(r.spec.policy[2].activation == Activation::kIdentity);
  testing::check_actions_match_pytorch(r, "gops_determ_policy_module.pt");
}

TEST_CASE("training checkpoints: the wrapped state dict is taken and named") {
  ExportOptions o;
  o.activation = Activation::kTanh;
  const ExportResult r = export_torch_fixture("training_checkpoint.pt", o);
  CHECK(r.spec.source.entry == "key 'model'");
  REQUIRE(r.notes.size() == 1);
  CHECK_THAT(r.notes[0], Contains("took the state dict under key 'model'") &&
                             Contains("'optimizer' (optimizer state)") &&
                             Contains("'epoch' (int)") && Contains("'losses' (list)"));
  testing::check_actions_match_pytorch(r, "training_checkpoint.pt");

  // actor/state_dict is taken: 'critic' and 'actor_target' are training networks.
  const ExportResult ac = export_torch_fixture("actor_critic_checkpoint.pt", o);
  CHECK(ac.spec.source.entry == "key 'actor/state_dict'");
  testing::check_actions_match_pytorch(ac, "actor_critic_checkpoint.pt");
  o.state_dict_key = "actor";  // the one state dict under 'actor'
  CHECK(export_torch_fixture("actor_critic_checkpoint.pt", o).spec.source.entry ==
        "key 'actor/state_dict'");
  o.state_dict_key = "critic/state_dict";
  const ExportResult critic = export_torch_fixture("actor_critic_checkpoint.pt", o);
  testing::check_actions_match_pytorch(critic, "actor_critic_checkpoint.pt critic/state_dict");

  const ExportResult wrapped_module = export_torch_fixture("wrapped_module_checkpoint.pt");
  CHECK(wrapped_module.spec.source.entry ==
        "key 'model', whole module (torch.nn.modules.container Sequential)");
  testing::check_actions_match_pytorch(wrapped_module, "wrapped_module_checkpoint.pt");
}

TEST_CASE("training checkpoints: several policies or none are errors listing what is there") {
  ExportOptions o;
  o.activation = Activation::kTanh;
  CHECK_THROWS_WITH(export_torch_fixture("two_policies_checkpoint.pt", o),
                    Contains("several state dicts hold a policy: 'pi_a', 'pi_b'; choose one with "
                             "--key NAME"));
  o.state_dict_key = "pi_b";
  CHECK(export_torch_fixture("two_policies_checkpoint.pt", o).spec.source.entry == "key 'pi_b'");
  o.state_dict_key = "pi_c";
  CHECK_THROWS_WITH(export_torch_fixture("two_policies_checkpoint.pt", o),
                    Contains("--key pi_c names no state dict or module") &&
                        Contains("'pi_a' (state dict, 4 tensors)"));
  o.state_dict_key.clear();
  CHECK_THROWS_WITH(export_torch_fixture("no_policy_checkpoint.pt", o),
                    Contains("holds no state dict (a dict of tensors) and no module") &&
                        Contains("'optimizer' (optimizer state), 'epoch' (int)"));
}

}  // namespace
}  // namespace flipnet::tools

// Activation names as users copy them from PyTorch code (LeakyReLU, nn.GELU, torch.nn.SiLU) are
// accepted by --activation, --output-activation and GOPS config.json; a parameter other than the
// one the runtime computes is refused, never silently replaced.
#include <catch2/catch.hpp>

#include "tools/common/tool_error.h"
#include "tools/export/activation_names.h"
#include "tools/export/gops_settings.h"

namespace flipnet::tools {
namespace {

using blob::Activation;
using Catch::Contains;

TEST_CASE("PyTorch class names, with or without nn. / torch.nn., in any case") {
  const std::pair<const char*, Activation> cases[] = {
      {"ReLU", Activation::kRelu},
      {"LeakyReLU", Activation::kLeakyRelu},
      {"nn.GELU", Activation::kGelu},
      {"torch.nn.SiLU", Activation::kSilu},
      {"Tanh", Activation::kTanh},
      {"nn.Sigmoid", Activation::kSigmoid},
      {"ELU", Activation::kElu},
      {"torch.nn.SELU", Activation::kSelu},
      {"Softplus", Activation::kSoftplus},
      {"nn.Identity", Activation::kIdentity},
      {"leakyrelu", Activation::kLeakyRelu},
      {"TORCH.NN.relu", Activation::kRelu},
      {"nn.ReLU()", Activation::kRelu},
      {"leaky_relu", Activation::kLeakyRelu},
      {"linear", Activation::kIdentity},
  };
  for (const auto& [name, activation] : cases) {
    INFO(name);
    CHECK(parse_activation(name, "--activation") == activation);
  }
  CHECK(gops_activation("LeakyReLU", "policy_hidden_activation") == Activation::kLeakyRelu);
  CHECK(parse_activation("nn.Tanh", "--output-activation") == Activation::kTanh);
}

TEST_CASE("a parameter is accepted only at the value the runtime computes") {
  CHECK(parse_activation("LeakyReLU(0.01)", "--activation") == Activation::kLeakyRelu);
  CHECK(parse_activation("nn.LeakyReLU(negative_slope=0.01)", "--activation") ==
        Activation::kLeakyRelu);
  CHECK(parse_activation("ELU(1.0)", "--activation") == Activation::kElu);
  CHECK(parse_activation("Softplus(beta=1)", "--activation") == Activation::kSoftplus);
  CHECK_THROWS_WITH(parse_activation("LeakyReLU(0.2)", "--activation"),
                    Contains("--activation: activation 'LeakyReLU(0.2)' is not supported") &&
                        Contains("leaky_relu has negative_slope 0.01"));
  CHECK_THROWS_WITH(parse_activation("nn.ELU(alpha=0.5)", "--activation"),
                    Contains("elu has alpha 1"));
  CHECK_THROWS_WITH(parse_activation("LeakyReLU(slope=0.01)", "--activation"),
                    Contains("unknown argument"));
  CHECK_THROWS_WITH(parse_activation("GELU(approximate='tanh')", "--output-activation"),
                    Contains("--output-activation: activation 'GELU(approximate='tanh')' with "
                             "arguments is not supported"));
  CHECK_THROWS_WITH(parse_activation("ReLU(0.2", "--activation"), Contains("unclosed"));
  CHECK_THROWS_WITH(parse_activation("nn.Swish", "--activation"),
                    Contains("unknown activation 'nn.Swish'") && Contains("LeakyReLU"));
  CHECK_THROWS_WITH(parse_activation("linear(2)", "--activation"), Contains("unknown activation"));
}

}  // namespace
}  // namespace flipnet::tools

#include "tools/export/activation_names.h"

#include <cctype>

#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

struct NamedActivation {
  const char* name;
  blob::Activation activation;
};

constexpr NamedActivation kNames[] = {
    {"identity", blob::Activation::kIdentity},
    {"relu", blob::Activation::kRelu},
    {"leaky_relu", blob::Activation::kLeakyRelu},
    {"elu", blob::Activation::kElu},
    {"selu", blob::Activation::kSelu},
    {"gelu", blob::Activation::kGelu},
    {"silu", blob::Activation::kSilu},
    {"tanh", blob::Activation::kTanh},
    {"sigmoid", blob::Activation::kSigmoid},
    {"softplus", blob::Activation::kSoftplus},
};

}  // namespace

blob::Activation parse_activation(const std::string& name, const std::string& what) {
  std::string lower;
  for (char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "linear") return blob::Activation::kIdentity;
  for (const auto& n : kNames) {
    if (lower == n.name) return n.activation;
  }
  throw ToolError(what + ": unknown activation '" + name +
                  "' (known: relu leaky_relu elu selu gelu silu tanh sigmoid softplus identity "
                  "linear)");
}

const char* activation_flag_name(blob::Activation activation) {
  for (const auto& n : kNames) {
    if (n.activation == activation) return n.name;
  }
  return "unknown";
}

}  // namespace flipnet::tools

#include "tools/export/activation_names.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>

#include "tools/common/tool_error.h"
#include "tools/export/number_format.h"

namespace flipnet::tools {
namespace {

struct NamedActivation {
  const char* name;
  blob::Activation activation;
  const char* pytorch;    // the torch.nn class
  const char* parameter;  // its one parameter the runtime fixes, or null
  double value;           // that parameter's value in the runtime (PyTorch's default)
};

constexpr NamedActivation kNames[] = {
    {"identity", blob::Activation::kIdentity, "Identity", nullptr, 0.0},
    {"relu", blob::Activation::kRelu, "ReLU", nullptr, 0.0},
    {"leaky_relu", blob::Activation::kLeakyRelu, "LeakyReLU", "negative_slope", 0.01},
    {"elu", blob::Activation::kElu, "ELU", "alpha", 1.0},
    {"selu", blob::Activation::kSelu, "SELU", nullptr, 0.0},
    {"gelu", blob::Activation::kGelu, "GELU", nullptr, 0.0},
    {"silu", blob::Activation::kSilu, "SiLU", nullptr, 0.0},
    {"tanh", blob::Activation::kTanh, "Tanh", nullptr, 0.0},
    {"sigmoid", blob::Activation::kSigmoid, "Sigmoid", nullptr, 0.0},
    {"softplus", blob::Activation::kSoftplus, "Softplus", "beta", 1.0},
};

constexpr const char* kKnown =
    "known: relu leaky_relu elu selu gelu silu tanh sigmoid softplus identity linear, or "
    "PyTorch's class names (ReLU, LeakyReLU, nn.GELU, torch.nn.SiLU, ...)";

std::string lowercase(const std::string& s) {
  std::string out;
  for (char c : s) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// "leaky_relu" and "LeakyReLU" both become "leakyrelu".
std::string squeezed(const std::string& s) {
  std::string out;
  for (char c : lowercase(s)) {
    if (c != '_') out += c;
  }
  return out;
}

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  size_t start = 0;
  while (start < s.size() && std::isspace(static_cast<unsigned char>(s[start]))) ++start;
  return s.substr(start);
}

// The "(...)" part of "LeakyReLU(0.2)": empty, or the one parameter at the runtime's value
// ("0.01", "negative_slope=0.01"); anything else is refused, saying what the runtime computes.
void check_arguments(const NamedActivation& n, std::string args, const std::string& name,
                     const std::string& what) {
  args = trim(args);
  if (args.empty()) return;
  const std::string fixed = n.parameter == nullptr
                                ? std::string(" (the runtime's ") + n.name + " has no parameter)"
                                : std::string(" (the runtime's ") + n.name + " has " + n.parameter +
                                      " " + format_number(n.value) +
                                      ", PyTorch's default; another value is not supported)";
  if (n.parameter == nullptr)
    throw ToolError(what + ": activation '" + name + "' with arguments is not supported" + fixed);
  const size_t equals = args.find('=');
  if (equals != std::string::npos) {
    if (trim(args.substr(0, equals)) != n.parameter)
      throw ToolError(what + ": activation '" + name + "': unknown argument" + fixed);
    args = trim(args.substr(equals + 1));
  }
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(args.c_str(), &end);
  if (args.empty() || *end != '\0' || errno == ERANGE || value != n.value)
    throw ToolError(what + ": activation '" + name + "' is not supported" + fixed);
}

}  // namespace

blob::Activation parse_activation(const std::string& name, const std::string& what) {
  std::string base = trim(name), args;
  const size_t open = base.find('(');
  if (open != std::string::npos) {
    if (base.back() != ')')
      throw ToolError(what + ": activation '" + name + "' has an unclosed '('");
    args = base.substr(open + 1, base.size() - open - 2);
    base = trim(base.substr(0, open));
  }
  std::string key = lowercase(base);
  for (const char* prefix : {"torch.nn.", "nn."}) {
    if (key.rfind(prefix, 0) == 0) {
      key = key.substr(std::string(prefix).size());
      break;
    }
  }
  if (key == "linear" && args.empty()) return blob::Activation::kIdentity;
  for (const auto& n : kNames) {
    if (squeezed(key) == squeezed(n.name)) {
      check_arguments(n, args, name, what);
      return n.activation;
    }
  }
  throw ToolError(what + ": unknown activation '" + name + "' (" + kKnown + ")");
}

std::optional<blob::Activation> activation_of_torch_class(const std::string& class_name) {
  if (class_name == "torch.nn.modules.linear Identity") return blob::Activation::kIdentity;
  const std::string module = "torch.nn.modules.activation ";
  if (class_name.compare(0, module.size(), module) != 0) return std::nullopt;
  for (const auto& n : kNames) {
    if (class_name.substr(module.size()) == n.pytorch) return n.activation;
  }
  return std::nullopt;
}

const char* activation_flag_name(blob::Activation activation) {
  for (const auto& n : kNames) {
    if (n.activation == activation) return n.name;
  }
  return "unknown";
}

}  // namespace flipnet::tools

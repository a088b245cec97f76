// Each activation against its PyTorch definition evaluated in double, and each slope against a
// central difference of that definition.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "runtime/activation.h"

using flipnet::blob::Activation;

namespace {

double reference(Activation a, double x) {
  switch (a) {
    case Activation::kIdentity:
      return x;
    case Activation::kRelu:
      return x > 0 ? x : 0;
    case Activation::kLeakyRelu:
      return x > 0 ? x : 0.01 * x;
    case Activation::kElu:
      return x > 0 ? x : std::exp(x) - 1;
    case Activation::kSelu:
      return 1.0507009873554804934193349852946 *
             (x > 0 ? x : 1.6732632423543772848170429916717 * (std::exp(x) - 1));
    case Activation::kGelu:
      return 0.5 * x * (1 + std::erf(x / std::sqrt(2.0)));
    case Activation::kSilu:
      return x / (1 + std::exp(-x));
    case Activation::kTanh:
      return std::tanh(x);
    case Activation::kSigmoid:
      return 1 / (1 + std::exp(-x));
    case Activation::kSoftplus:
      return x > 20 ? x : std::log1p(std::exp(x));
  }
  return 0;
}

}  // namespace

TEST_CASE("every activation matches its PyTorch definition and its slope", "[activation]") {
  std::vector<float> xs;
  for (int i = -400; i <= 400; ++i) xs.push_back(static_cast<float>(i) * 0.0625f + 0.013f);
  xs.push_back(25.0f);
  xs.push_back(-30.0f);
  for (uint32_t code = 0; code < flipnet::blob::kActivationCount; ++code) {
    const auto a = static_cast<Activation>(code);
    INFO("activation " << flipnet::activation_name(a));
    std::vector<float> post = xs;
    flipnet::apply_activation(a, post.data(), static_cast<uint32_t>(post.size()));
    std::vector<float> slope(xs.size());
    flipnet::activation_slope(a, xs.data(), post.data(), slope.data(),
                              static_cast<uint32_t>(xs.size()));
    for (size_t i = 0; i < xs.size(); ++i) {
      const double x = xs[i];
      const double expected = reference(a, x);
      CHECK(std::fabs(post[i] - expected) <= 2e-6 * std::max(1.0, std::fabs(expected)));
      const double h = 1e-5;
      const double numeric = (reference(a, x + h) - reference(a, x - h)) / (2 * h);
      CHECK(std::fabs(slope[i] - numeric) <= 2e-5 * std::max(1.0, std::fabs(numeric)));
    }
  }
  CHECK_FALSE(flipnet::is_known_activation(flipnet::blob::kActivationCount));
}

TEST_CASE("ReLU slope at zero is zero, as autograd", "[activation]") {
  float pre = 0.0f, post = 0.0f, slope = 1.0f;
  flipnet::activation_slope(Activation::kRelu, &pre, &post, &slope, 1);
  CHECK(slope == 0.0f);
}

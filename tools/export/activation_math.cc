#include "tools/export/activation_math.h"

#include <cmath>

namespace flipnet::tools {
namespace {

constexpr double kSeluAlpha = 1.6732632423543772848170429916717;
constexpr double kSeluScale = 1.0507009873554804934193349852946;
constexpr double kInvSqrt2 = 0.70710678118654752440084436210485;
constexpr double kInvSqrt2Pi = 0.39894228040143267793994605993438;

double sigmoid(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

}  // namespace

double activate(blob::Activation a, double x) {
  using blob::Activation;
  switch (a) {
    case Activation::kIdentity:
      return x;
    case Activation::kRelu:
      return x > 0.0 ? x : 0.0;
    case Activation::kLeakyRelu:
      return x > 0.0 ? x : 0.01 * x;
    case Activation::kElu:
      return x > 0.0 ? x : std::expm1(x);
    case Activation::kSelu:
      return kSeluScale * (x > 0.0 ? x : kSeluAlpha * std::expm1(x));
    case Activation::kGelu:
      return 0.5 * x * (1.0 + std::erf(x * kInvSqrt2));
    case Activation::kSilu:
      return x * sigmoid(x);
    case Activation::kTanh:
      return std::tanh(x);
    case Activation::kSigmoid:
      return sigmoid(x);
    case Activation::kSoftplus:
      return x > 20.0 ? x : std::log1p(std::exp(x));
  }
  return x;
}

double activation_derivative(blob::Activation a, double x) {
  using blob::Activation;
  switch (a) {
    case Activation::kIdentity:
      return 1.0;
    case Activation::kRelu:
      return x > 0.0 ? 1.0 : 0.0;
    case Activation::kLeakyRelu:
      return x > 0.0 ? 1.0 : 0.01;
    case Activation::kElu:
      return x > 0.0 ? 1.0 : std::exp(x);
    case Activation::kSelu:
      return kSeluScale * (x > 0.0 ? 1.0 : kSeluAlpha * std::exp(x));
    case Activation::kGelu:
      return 0.5 * (1.0 + std::erf(x * kInvSqrt2)) + x * kInvSqrt2Pi * std::exp(-0.5 * x * x);
    case Activation::kSilu: {
      const double s = sigmoid(x);
      return s * (1.0 + x * (1.0 - s));
    }
    case Activation::kTanh: {
      const double t = std::tanh(x);
      return 1.0 - t * t;
    }
    case Activation::kSigmoid: {
      const double s = sigmoid(x);
      return s * (1.0 - s);
    }
    case Activation::kSoftplus:
      return x > 20.0 ? 1.0 : sigmoid(x);
  }
  return 1.0;
}

}  // namespace flipnet::tools

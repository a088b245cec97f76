#include "runtime/activation.h"

#include <cmath>

namespace flipnet {
namespace {

constexpr float kLeakySlope = 0.01f;
constexpr float kSeluAlpha = 1.6732632423543772f;
constexpr float kSeluScale = 1.0507009873554805f;
constexpr float kSoftplusThreshold = 20.0f;
constexpr float kInvSqrt2 = 0.70710678118654752f;
constexpr float kInvSqrt2Pi = 0.39894228040143268f;

inline float sigmoid(float x) {
  return 1.0f / (1.0f + std::exp(-x));
}

inline float activate(blob::Activation a, float x) {
  switch (a) {
    case blob::Activation::kIdentity:
      return x;
    case blob::Activation::kRelu:
      return x > 0.0f ? x : 0.0f;
    case blob::Activation::kLeakyRelu:
      return x > 0.0f ? x : kLeakySlope * x;
    case blob::Activation::kElu:
      return x > 0.0f ? x : std::expm1(x);
    case blob::Activation::kSelu:
      return kSeluScale * (x > 0.0f ? x : kSeluAlpha * std::expm1(x));
    case blob::Activation::kGelu:
      return 0.5f * x * (1.0f + std::erf(x * kInvSqrt2));
    case blob::Activation::kSilu:
      return x * sigmoid(x);
    case blob::Activation::kTanh:
      return std::tanh(x);
    case blob::Activation::kSigmoid:
      return sigmoid(x);
    case blob::Activation::kSoftplus:
      return x > kSoftplusThreshold ? x : std::log1p(std::exp(x));
  }
  return x;
}

inline float slope_of(blob::Activation a, float x, float y) {
  switch (a) {
    case blob::Activation::kIdentity:
      return 1.0f;
    case blob::Activation::kRelu:
      return x > 0.0f ? 1.0f : 0.0f;
    case blob::Activation::kLeakyRelu:
      return x > 0.0f ? 1.0f : kLeakySlope;
    case blob::Activation::kElu:
      return x > 0.0f ? 1.0f : y + 1.0f;
    case blob::Activation::kSelu:
      return x > 0.0f ? kSeluScale : y + kSeluScale * kSeluAlpha;
    case blob::Activation::kGelu:
      return 0.5f * (1.0f + std::erf(x * kInvSqrt2)) + x * kInvSqrt2Pi * std::exp(-0.5f * x * x);
    case blob::Activation::kSilu: {
      const float s = sigmoid(x);
      return s * (1.0f + x * (1.0f - s));
    }
    case blob::Activation::kTanh:
      return 1.0f - y * y;
    case blob::Activation::kSigmoid:
      return y * (1.0f - y);
    case blob::Activation::kSoftplus:
      return x > kSoftplusThreshold ? 1.0f : sigmoid(x);
  }
  return 1.0f;
}

// The activation is a template argument so the per-element switch folds away.
template <blob::Activation A>
void activate_all(float* values, uint32_t count) {
  for (uint32_t i = 0; i < count; ++i) values[i] = activate(A, values[i]);
}
template <blob::Activation A>
void slope_all(const float* pre, const float* post, float* slope, uint32_t count) {
  for (uint32_t i = 0; i < count; ++i) slope[i] = slope_of(A, pre[i], post[i]);
}

template <template <blob::Activation> class Kernel, typename... Args>
void dispatch(blob::Activation activation, Args... args) {
  using A = blob::Activation;
  switch (activation) {
    case A::kIdentity:
      return Kernel<A::kIdentity>::run(args...);
    case A::kRelu:
      return Kernel<A::kRelu>::run(args...);
    case A::kLeakyRelu:
      return Kernel<A::kLeakyRelu>::run(args...);
    case A::kElu:
      return Kernel<A::kElu>::run(args...);
    case A::kSelu:
      return Kernel<A::kSelu>::run(args...);
    case A::kGelu:
      return Kernel<A::kGelu>::run(args...);
    case A::kSilu:
      return Kernel<A::kSilu>::run(args...);
    case A::kTanh:
      return Kernel<A::kTanh>::run(args...);
    case A::kSigmoid:
      return Kernel<A::kSigmoid>::run(args...);
    case A::kSoftplus:
      return Kernel<A::kSoftplus>::run(args...);
  }
}
template <blob::Activation A>
struct ActivateKernel {
  static void run(float* values, uint32_t count) { activate_all<A>(values, count); }
};
template <blob::Activation A>
struct SlopeKernel {
  static void run(const float* pre, const float* post, float* slope, uint32_t count) {
    slope_all<A>(pre, post, slope, count);
  }
};

}  // namespace

bool is_known_activation(uint32_t value) {
  return value < blob::kActivationCount;
}

const char* activation_name(blob::Activation activation) {
  switch (activation) {
    case blob::Activation::kIdentity:
      return "identity";
    case blob::Activation::kRelu:
      return "relu";
    case blob::Activation::kLeakyRelu:
      return "leaky_relu";
    case blob::Activation::kElu:
      return "elu";
    case blob::Activation::kSelu:
      return "selu";
    case blob::Activation::kGelu:
      return "gelu";
    case blob::Activation::kSilu:
      return "silu";
    case blob::Activation::kTanh:
      return "tanh";
    case blob::Activation::kSigmoid:
      return "sigmoid";
    case blob::Activation::kSoftplus:
      return "softplus";
  }
  return "unknown";
}

void apply_activation(blob::Activation activation, float* values, uint32_t count) {
  dispatch<ActivateKernel>(activation, values, count);
}

void activation_slope(blob::Activation activation, const float* pre, const float* post,
                      float* slope, uint32_t count) {
  dispatch<SlopeKernel>(activation, pre, post, slope, count);
}

}  // namespace flipnet

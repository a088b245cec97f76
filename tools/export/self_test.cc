#include "tools/export/self_test.h"

#include <cmath>

#include "tools/common/tool_error.h"
#include "tools/export/number_format.h"
#include "tools/export/reference_policy.h"

namespace flipnet::tools {
namespace {

// SplitMix64: fully specified here, so every build draws the same numbers.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform_pm1() {  // [-1, 1)
    return static_cast<double>(next() >> 11) * (2.0 / 9007199254740992.0) - 1.0;
  }

 private:
  uint64_t state_;
};

constexpr uint64_t kSeed = 0x464C49504E455431ull;  // "FLIPNET1"
constexpr int kHalvings = 10;

// Is some action where a tanh (or sigmoid) has flattened out?
bool saturated(const ModelSpec& spec, const std::vector<double>& head,
               const std::vector<double>& action) {
  const blob::Activation last = spec.policy.back().activation;
  for (size_t i = 0; i < action.size(); ++i) {
    if (spec.output_map != blob::OutputMap::kNone && std::fabs(std::tanh(head[i])) > 0.995)
      return true;
    if (last == blob::Activation::kTanh && spec.architecture != blob::Architecture::kLipsNet &&
        std::fabs(head[i]) > 0.995)
      return true;
    if (last == blob::Activation::kSigmoid && spec.architecture != blob::Architecture::kLipsNet &&
        (head[i] < 0.0025 || head[i] > 0.9975))
      return true;
  }
  return false;
}

SelfTestVector draw(const ModelSpec& spec, double amplitude, bool* is_saturated) {
  SelfTestVector v;
  v.steps = self_test_rows(spec);
  SplitMix64 rng(kSeed);
  ReferencePolicy policy(spec);
  std::vector<double> action;
  for (uint32_t s = 0; s < v.steps; ++s) {
    std::vector<double> o(spec.obs_dim);
    for (uint32_t i = 0; i < spec.obs_dim; ++i) {
      const double u = amplitude * rng.uniform_pm1();
      const double scale = spec.input_scale.empty() ? 1.0 : spec.input_scale[i];
      const double shift = spec.input_shift.empty() ? 0.0 : spec.input_shift[i];
      double raw = (scale != 0.0 ? u / scale : u) - shift;
      if (!(std::fabs(raw) < 1e30)) raw = u;  // a near-zero scale: any value will do
      o[i] = static_cast<double>(static_cast<float>(raw));
    }
    v.inputs.insert(v.inputs.end(), o.begin(), o.end());
    // Only the last action is stored: the earlier steps only fill the window.
    if (s + 1 < v.steps) {
      policy.observe(o);
    } else {
      action = policy.step(o);
    }
  }
  for (size_t i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action[i]) || std::fabs(action[i]) > 3.4e38)
      throw ToolError("the reference policy's self-test action " + std::to_string(i) + " is " +
                      format_number(action[i]) + ": the model does not give finite actions");
  }
  v.expected = action;
  *is_saturated = saturated(spec, policy.last_head_output(), action);
  return v;
}

}  // namespace

uint32_t self_test_rows(const ModelSpec& spec) {
  return spec.obs_len + kSelfTestRowsPastWindow;
}

SelfTestVector make_self_test(const ModelSpec& spec) {
  bool is_saturated = false;
  const SelfTestVector first = draw(spec, 1.0, &is_saturated);
  double amplitude = 1.0;
  for (int k = 0; k < kHalvings && is_saturated; ++k) {
    amplitude /= 2.0;
    SelfTestVector v = draw(spec, amplitude, &is_saturated);
    if (!is_saturated) return v;
  }
  return first;
}

}  // namespace flipnet::tools

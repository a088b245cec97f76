#include "tools/sim/observation_noise.h"

#include <cmath>

#include "tools/common/number_text.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools::sim {

double SimRandom::uniform() {
  constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
  return static_cast<double>(engine_() >> 11) * kTwoToMinus53;
}

double SimRandom::uniform(double low, double high) {
  return low + (high - low) * uniform();
}

double SimRandom::gaussian() {
  constexpr double kTwoPi = 6.283185307179586476925;
  const double u1 = uniform();
  const double u2 = uniform();
  // 1 - u1 lies in (0, 1], so the logarithm is finite.
  return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(kTwoPi * u2);
}

NoiseSpec parse_noise_spec(const std::string& text, const std::string& flag) {
  if (text == "none") return {};
  const size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  NoiseSpec spec;
  if (kind == "uniform")
    spec.kind = NoiseKind::kUniform;
  else if (kind == "gaussian")
    spec.kind = NoiseKind::kGaussian;
  else
    throw ToolError(flag + ": unknown noise '" + text + "' (use none, uniform:A or gaussian:S)");
  if (colon == std::string::npos)
    throw ToolError(flag + ": '" + text + "' needs an amplitude, e.g. " + kind + ":0.05");
  try {
    spec.amplitude = parse_number(text.substr(colon + 1), flag);
  } catch (const ToolError&) {
    throw ToolError(flag + ": the amplitude in '" + text + "' is not a finite number");
  }
  if (spec.amplitude < 0.0) throw ToolError(flag + ": the amplitude in '" + text + "' is negative");
  return spec;
}

const char* noise_kind_name(NoiseKind kind) {
  switch (kind) {
    case NoiseKind::kUniform:
      return "uniform";
    case NoiseKind::kGaussian:
      return "gaussian";
    case NoiseKind::kNone:
      break;
  }
  return "none";
}

std::string noise_spec_text(const NoiseSpec& spec) {
  if (spec.kind == NoiseKind::kNone) return "none";
  return std::string(noise_kind_name(spec.kind)) + ":" + shortest_text(spec.amplitude);
}

void add_noise(const NoiseSpec& spec, SimRandom& random, std::vector<double>& observation) {
  for (double& value : observation) {
    if (spec.kind == NoiseKind::kUniform)
      value += spec.amplitude * (2.0 * random.uniform() - 1.0);
    else if (spec.kind == NoiseKind::kGaussian)
      value += spec.amplitude * random.gaussian();
  }
}

}  // namespace flipnet::tools::sim

// The observation noise a run applies, as --noise spells it: none, uniform:A (each component
// plus A (2U - 1)) or gaussian:S (each component plus S N(0, 1)); A and S finite and >= 0.
#pragma once

#include <string>
#include <vector>

#include "tools/sim/sim_random.h"

namespace flipnet::tools::sim {

enum class NoiseKind { kNone, kUniform, kGaussian };

struct NoiseSpec {
  NoiseKind kind = NoiseKind::kNone;
  double amplitude = 0.0;  // A or S, in observation units
};

// Throws ToolError naming `flag` and the text.
NoiseSpec parse_noise_spec(const std::string& text, const std::string& flag = "--noise");
// "none", "uniform:0.1", "gaussian:0.05": parse_noise_spec reads it back.
std::string noise_spec_text(const NoiseSpec& spec);
const char* noise_kind_name(NoiseKind kind);

// Adds one draw per component, in component order, to `observation`; a Gaussian draw takes two
// uniforms (SimRandom::gaussian). kNone draws nothing.
void add_noise(const NoiseSpec& spec, SimRandom& random, std::vector<double>& observation);

}  // namespace flipnet::tools::sim

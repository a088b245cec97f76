// A run's randomness: the generator every draw comes from, and the observation noise drawn
// from it.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace flipnet::tools::sim {

// The simulator's one source of randomness. std::mt19937_64's output sequence is fixed exactly by
// the C++ standard, but std::uniform_real_distribution and std::normal_distribution are
// implementation-defined (their values differ between standard libraries), so the conversions
// are our own: U = (top 53 bits) * 2^-53 and Box-Muller for N(0, 1).
class SimRandom {
 public:
  explicit SimRandom(uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1): one engine output, its top 53 bits times 2^-53 (exact in double).
  double uniform();
  // low + (high - low) * uniform().
  double uniform(double low, double high);
  // Standard normal by Box-Muller from two fresh uniforms U1, U2 (no value is cached, so every
  // draw consumes exactly two engine outputs): sqrt(-2 ln(1 - U1)) * cos(2 pi U2).
  double gaussian();

 private:
  std::mt19937_64 engine_;
};

// The observation noise a run applies, as --noise spells it: none, uniform:A (each component
// plus A (2U - 1)) or gaussian:S (each component plus S N(0, 1)); A and S finite and >= 0.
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

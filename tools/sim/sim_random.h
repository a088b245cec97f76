// The simulator's one source of randomness. std::mt19937_64's output sequence is fixed exactly by
// the C++ standard, but std::uniform_real_distribution and std::normal_distribution are
// implementation-defined (their values differ between standard libraries), so the conversions
// are our own: U = (top 53 bits) * 2^-53 and Box-Muller for N(0, 1).
#pragma once

#include <cstdint>
#include <random>

namespace flipnet::tools::sim {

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

}  // namespace flipnet::tools::sim

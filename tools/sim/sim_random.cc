#include "tools/sim/sim_random.h"

#include <cmath>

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

}  // namespace flipnet::tools::sim

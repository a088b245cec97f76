// The random stream is the same on every platform: std::mt19937_64's sequence is fixed by the
// standard (its published check value is tested here), and our conversions are pinned to values
// computed by an independent Python implementation of MT19937-64.
#include <catch2/catch.hpp>

#include <random>

#include "tools/sim/experiment.h"
#include "tools/sim/observation_noise.h"
#include "tools/sim/plant.h"

namespace sim = flipnet::tools::sim;

TEST_CASE("mt19937_64 gives the standard's check value", "[random]") {
  std::mt19937_64 engine;  // default seed 5489
  std::mt19937_64::result_type value = 0;
  for (int i = 0; i < 10000; ++i) value = engine();
  CHECK(value == 9981545732273789042ull);
}

TEST_CASE("uniforms for seed 1 are the top 53 bits of the engine, exactly", "[random]") {
  sim::SimRandom random(1);
  CHECK(random.uniform() == 0.13387664401253263);
  CHECK(random.uniform() == 0.13640703636619722);
  CHECK(random.uniform() == 0.4512149038445381);
  CHECK(random.uniform() == 0.02102422841672702);
}

TEST_CASE("gaussians for seed 1 are Box-Muller of two uniforms each", "[random]") {
  sim::SimRandom random(1);
  CHECK(random.gaussian() == Approx(0.35099249780849107).epsilon(1e-14));
  CHECK(random.gaussian() == Approx(1.0859449105047105).epsilon(1e-14));
}

TEST_CASE("the initial state is the first draws of the run's generator", "[random]") {
  sim::DoubleIntegrator plant;
  sim::SimRandom random(1);
  const std::vector<double> state = sim::draw_initial_state(plant, random);
  CHECK(state[0] == -2.0 + 4.0 * 0.13387664401253263);
  CHECK(state[1] == -1.0 + 2.0 * 0.13640703636619722);
  CHECK(state[0] == Approx(-1.4644934239498695).epsilon(1e-15));
}

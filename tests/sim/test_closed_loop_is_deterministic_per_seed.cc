// A seed fixes a run: the same seed twice gives the same trace bit for bit (through the real
// runtime and blob), another seed another one; and every controller faces the initial state and
// noise the run's generator prescribes (docs/simulation.md, "Random stream").
#include <catch2/catch.hpp>

#include <string>

#include "tools/sim/controller.h"
#include "tools/sim/experiment.h"
#include "tools/sim/plant.h"
#include "tools/sim/policy_controller.h"

namespace sim = flipnet::tools::sim;

namespace {

const std::string kBlob =
    std::string(FLIPNET_SOURCE_DIR) + "/models/double-integrator/flipnet.flip";

bool same(const sim::RunTrace& a, const sim::RunTrace& b) {
  return a.initial_state == b.initial_state && a.states == b.states &&
         a.observations == b.observations && a.actions == b.actions &&
         a.stage_costs == b.stage_costs;
}

sim::RunSetup setup(uint64_t seed, const char* noise) {
  sim::RunSetup s;
  s.seed = seed;
  s.noise = sim::parse_noise_spec(noise);
  s.steps = 150;
  return s;
}

}  // namespace

TEST_CASE("the same seed gives the same run, another seed another run", "[closed-loop]") {
  sim::DoubleIntegrator plant;
  sim::PolicyController policy(kBlob, plant);
  for (const char* noise : {"uniform:0.05", "gaussian:0.05"}) {
    INFO(noise);
    const sim::RunTrace first = sim::run_closed_loop(plant, policy, setup(3, noise));
    const sim::RunTrace again = sim::run_closed_loop(plant, policy, setup(3, noise));
    const sim::RunTrace other = sim::run_closed_loop(plant, policy, setup(4, noise));
    REQUIRE(first.steps() == 150);
    CHECK(same(first, again));  // also proves the policy's history is reset per run
    CHECK(first.initial_state != other.initial_state);
    CHECK(first.actions != other.actions);
  }
}

TEST_CASE("a given initial state leaves the noise of the seed unchanged", "[closed-loop]") {
  sim::DoubleIntegrator plant;
  sim::LqrController lqr(plant);
  sim::RunSetup drawn = setup(9, "uniform:0.1");
  const sim::RunTrace a = sim::run_closed_loop(plant, lqr, drawn);
  sim::RunSetup given = drawn;
  given.initial_state = a.initial_state;
  CHECK(same(a, sim::run_closed_loop(plant, lqr, given)));
}

TEST_CASE("every controller sees the state plus the seed's noise draws, in order",
          "[closed-loop]") {
  sim::LaneKeeping plant;
  sim::LqrController lqr(plant);
  sim::DoubleIntegrator di;
  sim::PolicyController policy(kBlob, di);
  struct Case {
    sim::Plant* plant;
    sim::Controller* controller;
  } cases[] = {{&plant, &lqr}, {&di, &policy}};
  for (const Case& c : cases) {
    INFO(c.plant->info().name);
    for (const char* noise : {"uniform:0.2", "gaussian:0.1"}) {
      INFO(noise);
      const sim::RunSetup s = setup(11, noise);
      const sim::RunTrace trace = sim::run_closed_loop(*c.plant, *c.controller, s);
      sim::SimRandom random(11);
      CHECK(sim::draw_initial_state(*c.plant, random) == trace.initial_state);
      for (size_t t = 0; t < trace.steps(); ++t) {
        std::vector<double> expected = c.plant->observation_of(trace.states[t]);
        sim::add_noise(s.noise, random, expected);
        const std::vector<float> seen(expected.begin(), expected.end());
        INFO("step " << t);
        REQUIRE(trace.observations[t] == seen);
      }
    }
  }
}

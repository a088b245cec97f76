// The LQR baseline against independent numpy references (same definitions, float64): the gain K
// of each plant's linearization, and the mean stage cost of 200 noise-free steps from a fixed
// state. The double-precision law must match to 1e-9; through the simulator's float32
// observations the cost moves by a few 1e-9 (observations are rounded to float), so the closed
// loop is held to 1e-7.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "tools/sim/controller.h"
#include "tools/sim/experiment.h"
#include "tools/sim/plant.h"
#include "tools/sim/run_metrics.h"

namespace sim = flipnet::tools::sim;

namespace {

struct Reference {
  const char* plant;
  double k[2];
  std::vector<double> initial_state;
  double mean_cost;
};

const Reference kReferences[] = {
    {"double-integrator", {7.60447174, 4.97764814}, {1.5, -0.5}, 0.08413984649077635},
    {"lane-keeping", {7.90728848, 24.19003024}, {1.0, 0.03}, 0.05779342197566461},
};

double relative_error(double got, double expected) {
  return std::fabs(got - expected) / std::fabs(expected);
}

// The control law in double on the true state: what the numpy reference computes.
double double_precision_mean_cost(sim::Plant& plant, const sim::LqrController& lqr,
                                  const std::vector<double>& initial_state, size_t steps) {
  plant.reset(initial_state);
  double sum = 0.0;
  for (size_t t = 0; t < steps; ++t) {
    const std::vector<double> u = lqr.action_for_state(plant.state());
    sum += plant.stage_cost(u);
    plant.advance(u);
  }
  return sum / static_cast<double>(steps);
}

}  // namespace

TEST_CASE("LQR gains match the numpy references", "[lqr]") {
  for (const Reference& ref : kReferences) {
    INFO(ref.plant);
    const auto plant = sim::make_plant(ref.plant);
    const sim::LqrController lqr(*plant);
    REQUIRE(lqr.gain().rows() == 1);
    REQUIRE(lqr.gain().cols() == 2);
    CHECK(std::fabs(lqr.gain()(0, 0) - ref.k[0]) <= 1e-6);
    CHECK(std::fabs(lqr.gain()(0, 1) - ref.k[1]) <= 1e-6);
  }
}

TEST_CASE("LQR mean stage cost matches the numpy references", "[lqr]") {
  for (const Reference& ref : kReferences) {
    INFO(ref.plant);
    const auto plant = sim::make_plant(ref.plant);
    sim::LqrController lqr(*plant);
    const double exact = double_precision_mean_cost(*plant, lqr, ref.initial_state, 200);
    CHECK(relative_error(exact, ref.mean_cost) <= 1e-9);

    sim::RunSetup setup;
    setup.steps = 200;
    setup.initial_state = ref.initial_state;
    const sim::RunMetrics loop = sim::measure_run(sim::run_closed_loop(*plant, lqr, setup));
    CHECK(relative_error(loop.cost, ref.mean_cost) <= 1e-7);
  }
}

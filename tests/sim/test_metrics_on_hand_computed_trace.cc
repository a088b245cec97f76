// The metric definitions of docs/simulation.md on a trace small enough to compute by hand.
#include <catch2/catch.hpp>

#include <cmath>

#include "tools/common/tool_error.h"
#include "tools/sim/run_metrics.h"

namespace sim = flipnet::tools::sim;

namespace {

sim::RunTrace hand_trace() {
  sim::RunTrace trace;
  trace.seed = 7;
  trace.actions = {{0.0, 1.0}, {0.5, 1.0}, {-0.5, 1.0}, {-0.5, 0.0}};
  trace.stage_costs = {1.0, 2.0, 3.0, 6.0};
  return trace;
}

sim::RunMetrics metrics(double cost, double fluctuation) {
  sim::RunMetrics m;
  m.cost = cost;
  m.action_fluctuation = fluctuation;
  m.action_fluctuation_per_dim = {fluctuation};
  return m;
}

}  // namespace

TEST_CASE("cost is the mean stage cost, fluctuation the mean |u_t - u_t-1| per dimension",
          "[metrics]") {
  const sim::RunMetrics m = sim::measure_run(hand_trace());
  CHECK(m.seed == 7);
  CHECK(m.cost == 3.0);  // (1 + 2 + 3 + 6) / 4
  REQUIRE(m.action_fluctuation_per_dim.size() == 2);
  CHECK(m.action_fluctuation_per_dim[0] == 0.5);              // (0.5 + 1 + 0) / 3
  CHECK(m.action_fluctuation_per_dim[1] == Approx(1.0 / 3));  // (0 + 0 + 1) / 3
  CHECK(m.action_fluctuation == Approx(5.0 / 12));            // mean over the 2 dimensions
}

TEST_CASE("a run needs two steps to have a fluctuation", "[metrics]") {
  sim::RunTrace one;
  one.actions = {{0.0}};
  one.stage_costs = {1.0};
  CHECK_THROWS_AS(sim::measure_run(one), flipnet::tools::ToolError);
}

TEST_CASE("across runs: mean and sample standard deviation, ratios of the means", "[metrics]") {
  const sim::ControllerStatistics model =
      sim::statistics_of({metrics(1.0, 0.5), metrics(3.0, 0.5)});
  CHECK(model.cost.mean == 2.0);
  CHECK(model.cost.sd == Approx(std::sqrt(2.0)));  // divisor R - 1
  CHECK(model.action_fluctuation.mean == 0.5);
  CHECK(model.action_fluctuation.sd == 0.0);
  CHECK(model.action_fluctuation_per_dim == std::vector<double>{0.5});
  CHECK(sim::spread_of({4.0}).sd == 0.0);

  const sim::ControllerStatistics baseline = sim::statistics_of({metrics(4.0, 1.0)});
  const sim::Ratios r = sim::ratios_of(model, baseline);
  CHECK(*r.action_fluctuation == 2.0);  // baseline / model
  CHECK(*r.cost == 0.5);                // model / baseline

  const sim::ControllerStatistics still = sim::statistics_of({metrics(0.0, 0.0)});
  const sim::Ratios undefined = sim::ratios_of(still, still);
  CHECK_FALSE(undefined.action_fluctuation.has_value());
  CHECK_FALSE(undefined.cost.has_value());
}

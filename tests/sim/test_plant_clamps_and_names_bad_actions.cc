// The plant clamps every action to [-1, 1] (a baseline may ask for more) and refuses a
// non-finite one with the step it happened at.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "tools/common/tool_error.h"
#include "tools/sim/plant.h"

using flipnet::tools::ToolError;
using flipnet::tools::sim::DoubleIntegrator;
using flipnet::tools::sim::LaneKeeping;

TEST_CASE("an action beyond +-1 acts like +-1", "[plant]") {
  DoubleIntegrator clamped, saturated;
  clamped.reset({0.5, 0.0});
  saturated.reset({0.5, 0.0});
  CHECK(clamped.stage_cost({7.0}) == saturated.stage_cost({1.0}));
  clamped.advance({-7.0});
  saturated.advance({-1.0});
  CHECK(clamped.state() == saturated.state());
  CHECK(clamped.state()[1] == Approx(-0.1));
}

TEST_CASE("a non-finite action is an error naming the step", "[plant]") {
  using Catch::Matchers::Contains;
  LaneKeeping plant;
  plant.reset({0.1, 0.0});
  plant.advance({0.2});
  plant.advance({0.2});
  CHECK_THROWS_WITH(plant.advance({std::nan("")}),
                    Contains("lane-keeping: step 2") && Contains("NaN or infinite"));
  CHECK_THROWS_WITH(plant.stage_cost({std::numeric_limits<double>::infinity()}),
                    Contains("step 2"));
  CHECK_THROWS_AS(plant.advance({0.1, 0.2}), ToolError);
  CHECK_THROWS_WITH(plant.reset({0.0}), Contains("initial state has 1 values"));
  CHECK(plant.step() == 2);
}

TEST_CASE("lane keeping observes the heading in degrees", "[plant]") {
  LaneKeeping plant;
  plant.reset({0.25, 0.01});
  const std::vector<double> obs = plant.observation();
  CHECK(obs[0] == 0.25);
  CHECK(obs[1] == Approx(0.01 * 180.0 / LaneKeeping::kPi).epsilon(1e-15));
  CHECK(plant.state_from_observation(obs)[1] == Approx(0.01).epsilon(1e-15));
}

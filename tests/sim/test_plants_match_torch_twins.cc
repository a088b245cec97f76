// The C++ plants are the reference the torch twins (tools/train/plants.py) are trained through:
// along the fixture's whole trajectory (actions beyond +-1 included, to exercise the clamp) both
// must agree on every observation, stage cost and state.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tools/sim/plant.h"

namespace {

constexpr double kRelative = 1e-12;

bool close(double a, double b) {
  return std::fabs(a - b) <= kRelative * std::fmax(std::fabs(b), 1e-12);
}

void check_vector(const std::vector<double>& got, const nlohmann::json& expected, size_t t,
                  const char* what) {
  REQUIRE(got.size() == expected.size());
  for (size_t i = 0; i < got.size(); ++i) {
    INFO(what << " at step " << t << " component " << i);
    CHECK(close(got[i], expected[i].get<double>()));
  }
}

nlohmann::json fixture() {
  const std::string path = std::string(FLIPNET_SOURCE_DIR) + "/tests/sim/fixtures/plant_twins.json";
  std::ifstream in(path);
  INFO(path << " is written by tools/train/plants.py");
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("both plants reproduce their torch twins along the fixture trajectory", "[plant]") {
  const nlohmann::json twins = fixture();
  for (const std::string& name : flipnet::tools::sim::plant_names()) {
    INFO("plant " << name);
    REQUIRE(twins.contains(name));
    const nlohmann::json& record = twins[name];
    const auto plant = flipnet::tools::sim::make_plant(name);
    plant->reset(record["initial_state"].get<std::vector<double>>());
    const size_t steps = record["actions"].size();
    REQUIRE(steps > 0);
    REQUIRE(record["observations"].size() == steps);
    REQUIRE(record["stage_costs"].size() == steps);
    REQUIRE(record["states"].size() == steps);
    bool clamp_exercised = false;
    for (size_t t = 0; t < steps; ++t) {
      const auto action = record["actions"][t].get<std::vector<double>>();
      for (double u : action) clamp_exercised = clamp_exercised || std::fabs(u) > 1.0;
      check_vector(plant->observation(), record["observations"][t], t, "observation");
      INFO("stage cost at step " << t);
      CHECK(close(plant->stage_cost(action), record["stage_costs"][t].get<double>()));
      plant->advance(action);
      check_vector(plant->state(), record["states"][t], t, "state");
    }
    CHECK(clamp_exercised);
  }
}

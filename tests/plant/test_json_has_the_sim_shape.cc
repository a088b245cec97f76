// flipnet-plant's JSON is flipnet-sim's, key for key, with the ECU in the model's place and a
// "bus" object added, so scripts that read one read the other.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tests/plant/fake_bus.h"
#include "tests/plant/fake_ecu.h"
#include "tests/plant/model_binding.h"
#include "tools/plant/bus_controller.h"
#include "tools/plant/plant_report.h"
#include "tools/sim/experiment.h"
#include "tools/sim/sim_report.h"

namespace flipnet::tools::plant::testing {
namespace {

std::vector<std::string> keys_of(const nlohmann::ordered_json& j) {
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  return keys;
}

TEST_CASE("the JSON has flipnet-sim's keys, the ECU as the model and a bus object") {
  const auto m = model_binding("double-integrator");
  FakeEcuOptions options;
  options.period_ns = m->cycle_ns;
  FakeEcu ecu(m->blob_path, options);
  FakeBus bus(ecu);
  BusController controller(m->binding, bus, BusTiming{});
  PlantPlan plan;
  plan.plant = "double-integrator";
  plan.interface = "vcan0";
  plan.setup.runs = 2;
  plan.setup.steps = 20;
  plan.setup.levels = {{sim::NoiseKind::kGaussian, 0.05}};
  const auto result = sim::run_experiment(*m->plant, controller, nullptr, plan.setup);
  const sim::SimPlan sim_plan = sim_plan_of(plan);
  const sim::SimReport report{*m->plant, sim_plan, result};
  const BusSummary summary{
      "vcan0", "di.dbc", "FLIPNET_Status", controller.runs(), controller.last_status(), 0, 0};

  const auto ours = nlohmann::ordered_json::parse(plant_json(report, summary));
  const auto sims = nlohmann::ordered_json::parse(sim::report_json(report));
  std::vector<std::string> expected = keys_of(sims);
  expected.push_back("bus");
  CHECK(keys_of(ours) == expected);
  CHECK(keys_of(ours["model"]) == keys_of(sims["model"]));
  CHECK(ours["model"]["controller"] == "ecu");
  CHECK(ours["model"]["path"] == "vcan0");
  CHECK(ours["levels"][0]["model"]["controller"] == "ecu");
  CHECK(ours["model"]["runs"] == sims["model"]["runs"]);
  CHECK(ours["cost"] == sims["cost"]);
  CHECK(ours["seeds"] == nlohmann::ordered_json::array({1, 2}));
  const auto& b = ours["bus"];
  CHECK(b["interface"] == "vcan0");
  CHECK(b["non_run_cycles"] == 0);
  REQUIRE(b["runs"].size() == 2);
  CHECK(b["runs"][0]["warmup_cycles"] == options.good_cycles_to_run - 1);
  CHECK(b["last_status"]["state"] == "RUN");
  CHECK(b["last_status"]["bus_state"] == "error-active");
}

}  // namespace
}  // namespace flipnet::tools::plant::testing

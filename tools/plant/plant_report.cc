#include "tools/plant/plant_report.h"

#include <nlohmann/json.hpp>

#include "tools/sim/sim_report.h"

namespace flipnet::tools::plant {
namespace {

void mark_ecu(nlohmann::ordered_json& model, const std::string& interface) {
  model["controller"] = "ecu";
  model["path"] = interface;
}

}  // namespace

sim::SimPlan sim_plan_of(const PlantPlan& plan) {
  sim::SimPlan out;
  out.plant = plan.plant;
  out.model = {sim::ControllerChoice::Kind::kBlob, "ECU on " + plan.interface};
  out.setup = plan.setup;
  out.csv = plan.csv;
  out.json = plan.json;
  out.force = plan.force;
  out.quiet = plan.quiet;
  return out;
}

std::string plant_json(const sim::SimReport& report, const BusSummary& bus) {
  auto j = nlohmann::ordered_json::parse(sim::report_json(report));
  mark_ecu(j["model"], bus.interface);
  for (auto& level : j["levels"]) mark_ecu(level["model"], bus.interface);
  j["bus"] = bus_summary_json(bus);
  return j.dump(2) + "\n";
}

}  // namespace flipnet::tools::plant

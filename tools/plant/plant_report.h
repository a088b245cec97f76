// flipnet-plant's reports through flipnet-sim's writers: the ECU on the bus stands where
// flipnet-sim has its model, so the summary, the CSV and the JSON have flipnet-sim's shape. The
// JSON's model says "controller": "ecu" with the interface as its path, and gains a "bus" object.
#pragma once

#include <string>

#include "tools/plant/bus_summary.h"
#include "tools/plant/plant_plan.h"
#include "tools/sim/sim_plan.h"
#include "tools/sim/sim_report.h"

namespace flipnet::tools::plant {

// The flipnet-sim plan of this run: the model is the ECU ("ECU on IFACE"), no baseline.
sim::SimPlan sim_plan_of(const PlantPlan& plan);

std::string plant_json(const sim::SimReport& report, const BusSummary& bus);

}  // namespace flipnet::tools::plant

// What the report writers (summary, CSV, SVG, JSON) are given: the plant, the plan and what the
// runs measured.
#pragma once

#include "tools/sim/experiment.h"
#include "tools/sim/plant.h"
#include "tools/sim/sim_plan.h"

namespace flipnet::tools::sim {

struct SimReport {
  const Plant& plant;
  const SimPlan& plan;
  const ExperimentResult& result;
};

}  // namespace flipnet::tools::sim

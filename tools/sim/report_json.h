// --json: every figure of the comparison, for scripts (docs/simulation.md, "JSON"). Top level
// `cost` and `action_fluctuation` are the model's at the first noise level; `model`, `baseline`
// and `ratios` repeat that level in full; `levels` has one entry per noise level (one without
// --sweep). Keys keep a fixed order, so the same run gives the same bytes.
#pragma once

#include <string>

#include "tools/sim/sim_report.h"

namespace flipnet::tools::sim {

std::string report_json(const SimReport& report);

}  // namespace flipnet::tools::sim

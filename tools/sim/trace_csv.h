// --csv: the per-step trace of run 1 at the first noise level,
//   step,time_s,<state names>,<observation names>,<action names>,stage_cost
// with a leading `controller` column (model rows, then baseline rows) when there is a baseline.
// States and costs print with 17 significant digits, the float32 observations with 9: enough to
// read every value back exactly.
#pragma once

#include <string>

#include "tools/sim/sim_report.h"

namespace flipnet::tools::sim {

std::string trace_csv(const SimReport& report);

}  // namespace flipnet::tools::sim

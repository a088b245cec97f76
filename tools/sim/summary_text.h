// What flipnet-sim prints for a person: a short summary of one noise level, or with --sweep a
// markdown table, one row per level.
#pragma once

#include <string>

#include "tools/sim/sim_report.h"

namespace flipnet::tools::sim {

std::string summary_text(const SimReport& report);
std::string sweep_table(const SimReport& report);

}  // namespace flipnet::tools::sim

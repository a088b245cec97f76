// What the report writers (summary, CSV, SVG, JSON) are given: the plant, the plan and what the
// runs measured.
#pragma once

#include <string>

#include "tools/sim/experiment.h"
#include "tools/sim/plant.h"
#include "tools/sim/sim_plan.h"

namespace flipnet::tools::sim {

struct SimReport {
  const Plant& plant;
  const SimPlan& plan;
  const ExperimentResult& result;
};

// What flipnet-sim prints for a person: a short summary of one noise level, or with --sweep a
// markdown table, one row per level.
std::string summary_text(const SimReport& report);
std::string sweep_table(const SimReport& report);

// --json: every figure of the comparison, for scripts (docs/simulation.md, "JSON"). Top level
// `cost` and `action_fluctuation` are the model's at the first noise level; `model`, `baseline`
// and `ratios` repeat that level in full; `levels` has one entry per noise level (one without
// --sweep). Keys keep a fixed order, so the same run gives the same bytes.
std::string report_json(const SimReport& report);

// --csv: the per-step trace of run 1 at the first noise level,
//   step,time_s,<state names>,<observation names>,<action names>,stage_cost
// with a leading `controller` column (model rows, then baseline rows) when there is a baseline.
// States and costs print with 17 significant digits, the float32 observations with 9: enough to
// read every value back exactly.
std::string trace_csv(const SimReport& report);

// --svg: run 1 at the first noise level as one self-contained SVG a person reads at a glance.
// One panel per state (the true state as a line, in observation units, and the noisy
// observations the controller saw as faint dots), one panel per action (model and baseline
// overlaid), a shared time axis in seconds, a legend, and a title with the plant, the noise and
// each controller's cost and action fluctuation over that run. Every series is one <polyline>.
std::string trace_svg(const SimReport& report);

}  // namespace flipnet::tools::sim

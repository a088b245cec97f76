// --svg: run 1 at the first noise level as one self-contained SVG a person reads at a glance.
// One panel per state (the true state as a line, in observation units, and the noisy
// observations the controller saw as faint dots), one panel per action (model and baseline
// overlaid), a shared time axis in seconds, a legend, and a title with the plant, the noise and
// each controller's cost and action fluctuation over that run. Every series is one <polyline>.
#pragma once

#include <string>

#include "tools/sim/sim_report.h"

namespace flipnet::tools::sim {

std::string trace_svg(const SimReport& report);

}  // namespace flipnet::tools::sim

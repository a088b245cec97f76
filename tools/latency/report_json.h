// --json: the run as one JSON object (docs/latency.md lists every field). Times are in
// microseconds with nanosecond resolution; absent settings are null.
#pragma once

#include <string>

#include "tools/latency/latency_report.h"

namespace flipnet::tools::latency {

std::string report_json(const LatencyReport& report);

}  // namespace flipnet::tools::latency

// --csv: one line per measured step, no header: "index,step_ns" (with --period-us
// "index,step_ns,wake_ns"); with --can one per exchange, "index,latency_ns,from_send_ns", -1
// for an exchange without an answer.
#pragma once

#include <string>

#include "tools/latency/latency_report.h"

namespace flipnet::tools::latency {

std::string report_csv(const LatencyReport& report);

}  // namespace flipnet::tools::latency

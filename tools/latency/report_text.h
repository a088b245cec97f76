// The summary on stdout: what ran, the statistics in microseconds, misses, memory, faults and
// heap calls, then the histogram in cyclictest's shape.
#pragma once

#include <string>

#include "tools/latency/latency_report.h"

namespace flipnet::tools::latency {

std::string report_text(const LatencyReport& report);

}  // namespace flipnet::tools::latency

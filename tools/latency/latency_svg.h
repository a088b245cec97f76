// --svg: one self-contained figure to read at a glance. Top: the histogram with a log count
// axis; bottom: the time series (each pixel column spans the min-max of its samples). Both carry
// labelled p50, p99, p99.9 and budget lines.
#pragma once

#include <string>

#include "tools/latency/latency_report.h"

namespace flipnet::tools::latency {

std::string latency_svg(const LatencyReport& report);

}  // namespace flipnet::tools::latency

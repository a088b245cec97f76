#include "tools/sim/sim_report.h"

#include <cstdio>

namespace flipnet::tools::sim {
namespace {

void append(std::string& row, const char* format, double value) {
  char text[40];
  std::snprintf(text, sizeof text, format, value);
  row += ',';
  row += text;
}

std::string rows(const RunTrace& trace, double dt, const std::string& controller) {
  std::string text;
  for (size_t t = 0; t < trace.steps(); ++t) {
    std::string row = controller.empty() ? "" : controller + ",";
    row += std::to_string(t);
    append(row, "%.10g", static_cast<double>(t) * dt);  // 0.3, not 0.30000000000000004
    for (double v : trace.states[t]) append(row, "%.17g", v);
    for (float v : trace.observations[t]) append(row, "%.9g", static_cast<double>(v));
    for (double v : trace.actions[t]) append(row, "%.17g", v);
    append(row, "%.17g", trace.stage_costs[t]);
    text += row + "\n";
  }
  return text;
}

}  // namespace

std::string trace_csv(const SimReport& r) {
  const PlantInfo& info = r.plant.info();
  const bool with_baseline = r.result.baseline_trace.has_value();
  std::string text = with_baseline ? "controller,step,time_s" : "step,time_s";
  for (const auto* channels : {&info.states, &info.observations, &info.actions}) {
    for (const Channel& c : *channels) text += "," + c.name;
  }
  text += ",stage_cost\n";
  text += rows(r.result.model_trace, info.dt, with_baseline ? "model" : "");
  if (with_baseline) text += rows(*r.result.baseline_trace, info.dt, "baseline");
  return text;
}

}  // namespace flipnet::tools::sim

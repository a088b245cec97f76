#include "tools/sim/sim_report.h"

#include <cstdio>
#include <optional>

#include "tools/common/number_text.h"

namespace flipnet::tools::sim {
namespace {

std::string figure(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string figure(const std::optional<double>& value) {
  return value ? figure(*value) : "n/a";
}

std::string spread(const Spread& s) {
  return figure(s.mean) + " ± " + figure(s.sd);
}

std::string heading(const SimReport& r, const std::string& noise) {
  const ExperimentSetup& s = r.plan.setup;
  std::string text = r.plant.info().name + ", noise " + noise + ", " + std::to_string(s.steps) +
                     " steps of " + shortest_text(r.plant.info().dt) + " s x " +
                     std::to_string(s.runs) + (s.runs == 1 ? " run" : " runs") + ", seed" +
                     (s.runs == 1 ? " " + std::to_string(s.first_seed)
                                  : "s " + std::to_string(s.first_seed) + ".." +
                                        std::to_string(s.first_seed + s.runs - 1));
  if (s.initial_state) {
    text += ", initial state ";
    for (size_t i = 0; i < s.initial_state->size(); ++i)
      text += (i ? "," : "") + shortest_text((*s.initial_state)[i]);
  }
  return text + "\n";
}

std::string controller_line(const char* role, const std::string& label,
                            const ControllerStatistics& stats) {
  char text[512];
  std::snprintf(text, sizeof text, "  %-9s %s\n            cost %s   action fluctuation %s\n", role,
                label.c_str(), spread(stats.cost).c_str(),
                spread(stats.action_fluctuation).c_str());
  return text;
}

}  // namespace

std::string summary_text(const SimReport& r) {
  const LevelResult& level = r.result.levels.front();
  std::string text = heading(r, noise_spec_text(level.noise));
  text += controller_line("model", r.plan.model.label(), level.model);
  if (level.baseline) {
    text += controller_line("baseline", r.plan.baseline->label(), *level.baseline);
    text += "  ratios    action fluctuation baseline/model " +
            figure(level.ratios->action_fluctuation) + ", cost model/baseline " +
            figure(level.ratios->cost) + "\n";
  }
  return text;
}

std::string sweep_table(const SimReport& r) {
  const LevelResult& first = r.result.levels.front();
  std::string text = heading(r, std::string(noise_kind_name(first.noise.kind)) + " (sweep)");
  text += "model: " + r.plan.model.label();
  if (r.plan.baseline) text += "; baseline: " + r.plan.baseline->label();
  text +=
      "\n\n| level | model cost ± sd | model AF | baseline cost | baseline AF | AF ratio | "
      "cost ratio |\n|---|---|---|---|---|---|---|\n";
  for (const LevelResult& level : r.result.levels) {
    text += "| " + shortest_text(level.noise.amplitude) + " | " + spread(level.model.cost) + " | " +
            figure(level.model.action_fluctuation.mean) + " | ";
    if (level.baseline) {
      text += figure(level.baseline->cost.mean) + " | " +
              figure(level.baseline->action_fluctuation.mean) + " | " +
              figure(level.ratios->action_fluctuation) + " | " + figure(level.ratios->cost) +
              " |\n";
    } else {
      text += "- | - | - | - |\n";
    }
  }
  return text;
}

}  // namespace flipnet::tools::sim

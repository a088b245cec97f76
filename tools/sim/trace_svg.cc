#include "tools/sim/sim_report.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "tools/common/svg_plot.h"
#include "tools/sim/run_metrics.h"

namespace flipnet::tools::sim {
namespace {

constexpr double kWidth = 960, kLeft = 90, kRight = 24, kTop = 112;
constexpr double kPanelHeight = 160, kPanelGap = 52;

struct Side {
  const char* role;
  std::string label;
  const RunTrace* trace;
  const char* colour;
};

struct Series {
  std::vector<double> line, dots;  // dots may be empty
};

std::string figure(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// The true state (noise-free observation) and the noisy observation, component `i`.
Series observation_series(const Plant& plant, const RunTrace& trace, size_t i) {
  Series s;
  for (size_t t = 0; t < trace.steps(); ++t) {
    s.line.push_back(plant.observation_of(trace.states[t])[i]);
    s.dots.push_back(static_cast<double>(trace.observations[t][i]));
  }
  return s;
}

Series action_series(const RunTrace& trace, size_t j) {
  Series s;
  for (const std::vector<double>& action : trace.actions) s.line.push_back(action[j]);
  return s;
}

Ticks value_ticks(const std::vector<Series>& all) {
  double low = 0.0, high = 0.0;
  bool first = true;
  for (const Series& s : all) {
    for (const auto* values : {&s.line, &s.dots}) {
      for (double v : *values) {
        low = first ? v : std::min(low, v);
        high = first ? v : std::max(high, v);
        first = false;
      }
    }
  }
  return nice_ticks(low, high);
}

std::string legend(const std::vector<Side>& sides) {
  std::string s = "<g class=\"legend\" font-size=\"12\">\n";
  double x = kLeft;
  for (const Side& side : sides) {
    const std::string text = std::string(side.role) + ": " + side.label;
    s += "<line x1=\"" + figure(x) + "\" y1=\"92\" x2=\"" + figure(x + 24) +
         "\" y2=\"92\" stroke=\"" + side.colour + "\" stroke-width=\"2\"/>\n";
    s += "<text x=\"" + figure(x + 30) + "\" y=\"96\">" + xml_escaped(text) + "</text>\n";
    x += 40 + 7.0 * static_cast<double>(text.size());
  }
  s += "<circle cx=\"" + figure(x + 10) + "\" cy=\"92\" r=\"2.5\" fill=\"#555\" " +
       "fill-opacity=\"0.4\"/>\n<text x=\"" + figure(x + 20) +
       "\" y=\"96\">noisy observation; lines: true state, action</text>\n";
  return s + "</g>\n";
}

std::string title(const SimReport& r, const std::vector<Side>& sides) {
  const RunTrace& run = *sides.front().trace;
  const std::string heading =
      r.plant.info().name + ", noise " + noise_spec_text(r.result.levels.front().noise) +
      ", run 1 (seed " + std::to_string(run.seed) + "), " + std::to_string(run.steps()) + " steps";
  std::string s = "<text x=\"" + figure(kLeft) + "\" y=\"28\" font-size=\"17\" " +
                  "font-weight=\"bold\">" + xml_escaped(heading) + "</text>\n";
  double y = 50;
  for (const Side& side : sides) {
    const RunMetrics m = measure_run(*side.trace);
    const std::string line = std::string(side.role) + " " + side.label + ": cost " +
                             figure(m.cost) + ", action fluctuation " +
                             figure(m.action_fluctuation);
    s += "<text x=\"" + figure(kLeft) + "\" y=\"" + figure(y) + "\" font-size=\"13\">" +
         xml_escaped(line) + "</text>\n";
    y += 18;
  }
  return s;
}

}  // namespace

std::string trace_svg(const SimReport& r) {
  const PlantInfo& info = r.plant.info();
  std::vector<Side> sides = {{"model", r.plan.model.label(), &r.result.model_trace, "#1f77b4"}};
  if (r.result.baseline_trace)
    sides.push_back({"baseline", r.plan.baseline->label(), &*r.result.baseline_trace, "#d62728"});

  const size_t steps = r.result.model_trace.steps();
  std::vector<double> times;
  for (size_t t = 0; t < steps; ++t) times.push_back(static_cast<double>(t) * info.dt);
  const Ticks time_ticks = nice_ticks(0.0, times.back());

  const size_t panels = info.observations.size() + info.actions.size();
  const double height = kTop + static_cast<double>(panels) * (kPanelHeight + kPanelGap) + 8;
  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + figure(kWidth) + "\" height=\"" +
         figure(height) + "\" viewBox=\"0 0 " + figure(kWidth) + " " + figure(height) +
         "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += title(r, sides) + legend(sides);

  double top = kTop;
  for (size_t panel = 0; panel < panels; ++panel, top += kPanelHeight + kPanelGap) {
    const bool is_state = panel < info.observations.size();
    const size_t index = is_state ? panel : panel - info.observations.size();
    std::vector<Series> series;
    for (const Side& side : sides)
      series.push_back(is_state ? observation_series(r.plant, *side.trace, index)
                                : action_series(*side.trace, index));
    const PlotArea area(kLeft, top, kWidth - kLeft - kRight, kPanelHeight, time_ticks,
                        value_ticks(series));
    const Channel& channel = is_state ? info.observations[index] : info.actions[index];
    svg += area.axes("time [s]", channel.label);
    for (size_t k = 0; k < sides.size(); ++k) {
      if (!series[k].dots.empty()) svg += area.dots(times, series[k].dots, sides[k].colour);
      svg += area.polyline(times, series[k].line, sides[k].colour,
                           std::string(sides[k].role) + " " + channel.name);
    }
  }
  return svg + "</svg>\n";
}

}  // namespace flipnet::tools::sim

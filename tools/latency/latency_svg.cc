#include "tools/latency/latency_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "tools/common/svg_plot.h"

namespace flipnet::tools::latency {
namespace {

constexpr double kWidth = 960, kLeft = 90, kRight = 150, kPanelHeight = 250;
constexpr double kHistogramTop = 112, kSeriesTop = kHistogramTop + kPanelHeight + 70;
constexpr double kHeight = kSeriesTop + kPanelHeight + 50;
constexpr double kPanelWidth = kWidth - kLeft - kRight;

std::string num(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", value);
  return text;
}

std::string figure(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

double us(int64_t ns) {
  return static_cast<double>(ns) * 1e-3;
}

struct Marker {
  const char* name;
  double value_us;
  const char* colour;
  bool dashed;
};

std::vector<Marker> markers(const LatencyReport& r) {
  std::vector<Marker> m = {{"p50", us(r.summary.p50_ns), "#2a9d3a", false},
                           {"p99", us(r.summary.p99_ns), "#e08a00", false},
                           {"p99.9", us(r.summary.p999_ns), "#c0392b", false}};
  if (r.plan.budget_ns > 0) m.push_back({"budget", us(r.plan.budget_ns), "#7b3fa0", true});
  return m;
}

std::string line(double x1, double y1, double x2, double y2, const char* colour, bool dashed) {
  return "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" +
         num(y2) + "\" stroke=\"" + colour + "\" stroke-width=\"1.5\"" +
         (dashed ? " stroke-dasharray=\"6 4\"" : "") + "/>\n";
}

std::string text(double x, double y, const std::string& content, const char* colour,
                 const char* anchor = "start") {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" fill=\"" + colour + "\" text-anchor=\"" +
         anchor + "\">" + xml_escaped(content) + "</text>\n";
}

std::string label(const Marker& m) {
  return std::string(m.name) + " " + figure(m.value_us) + " us";
}

// Labels beside their lines (lowest first, y decreasing up the panel), pushed apart so that
// none overlaps the one below it.
std::vector<double> spread_upwards(std::vector<double> positions, double gap) {
  for (size_t i = 1; i < positions.size(); ++i)
    positions[i] = std::min(positions[i], positions[i - 1] - gap);
  return positions;
}

Ticks decade_ticks(uint64_t largest_count) {
  Ticks t;
  t.low = std::log10(0.5);  // a bin of one sample still shows as a bar
  const int top = std::max(1, static_cast<int>(std::ceil(std::log10(
                                  static_cast<double>(std::max<uint64_t>(largest_count, 1))))));
  t.high = top;
  t.step = 1;
  for (int k = 0; k <= top; ++k) {
    t.values.push_back(k);
    char label_text[16];
    if (k <= 4) {
      std::snprintf(label_text, sizeof label_text, "%.0f", std::pow(10.0, k));
    } else {
      std::snprintf(label_text, sizeof label_text, "1e%d", k);
    }
    t.labels.push_back(label_text);
  }
  return t;
}

// A time axis: logarithmic when the samples span more than a decade (outliers of a shared
// machine next to a microsecond bulk), so both the bulk and the tail stay readable; else linear.
struct Scale {
  bool log = false;
  Ticks ticks;
  double at(double value) const { return log ? std::log10(std::max(value, 1e-3)) : value; }
};

// The largest 1-2-5 x 10^k value <= v (down) or the smallest >= v (up), v > 0.
double one_two_five(double v, bool up) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(v)));
  const double steps[] = {1, 2, 5, 10};
  if (up) {
    for (double m : steps) {
      if (m * magnitude >= v * (1 - 1e-12)) return m * magnitude;
    }
    return 10 * magnitude;
  }
  for (int i = 3; i >= 0; --i) {
    if (steps[i] * magnitude <= v * (1 + 1e-12)) return steps[i] * magnitude;
  }
  return magnitude;
}

Scale time_scale(double low, double high) {
  Scale scale;
  if (!(low > 0.0) || high <= 10.0 * low) {
    scale.ticks = nice_ticks(low, high, 8);
    return scale;
  }
  scale.log = true;
  const double first = one_two_five(low, false), last = one_two_five(high, true);
  scale.ticks.low = std::log10(first);
  scale.ticks.high = std::log10(last);
  scale.ticks.step = 1;
  const bool dense = scale.ticks.high - scale.ticks.low <= 3.0;
  for (double decade = std::pow(10.0, std::floor(scale.ticks.low)); decade <= last * 1.0001;
       decade *= 10) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * decade;
      if (v < first * 0.9999 || v > last * 1.0001 || (!dense && m != 1.0)) continue;
      char label_text[24];
      std::snprintf(label_text, sizeof label_text, "%g", v);
      scale.ticks.values.push_back(std::log10(v));
      scale.ticks.labels.push_back(label_text);
    }
  }
  return scale;
}

std::string histogram_panel(const LatencyReport& r) {
  const control::LatencyHistogram& h = r.histogram;
  const uint32_t bins = bins_in_use(h);
  const SampleSummary& s = r.summary;
  const double bin = us(h.bin_width_ns());
  double high = us(s.max_ns) + bin;
  if (r.plan.budget_ns > 0) high = std::max(high, us(r.plan.budget_ns) * 1.02);
  const double low = std::max(us(s.min_ns), bin) * 0.98;
  const Scale x = time_scale(low, high);
  uint64_t largest = 0;
  for (uint32_t i = 0; i < bins; ++i) largest = std::max<uint64_t>(largest, h.bin(i));
  const Ticks y = decade_ticks(largest);
  const PlotArea area(kLeft, kHistogramTop, kPanelWidth, kPanelHeight, x.ticks, y);
  const char* what = r.has_can ? "latency [us]" : "step time [us]";
  std::string out = area.axes(std::string(what) + (x.log ? " (log)" : ""), "count (log)");
  out += "<g class=\"bars\" fill=\"#4878b0\">\n";
  for (uint32_t i = 0; i < bins; ++i) {
    if (h.bin(i) == 0) continue;
    const double lower = us(static_cast<int64_t>(i) * h.bin_width_ns());
    const double left = area.px(std::max(x.at(lower), x.ticks.low));
    const double right = area.px(std::min(x.at(lower + bin), x.ticks.high));
    const double top = area.py(std::log10(static_cast<double>(h.bin(i))));
    out += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" +
           num(std::max(right - left, 1.0)) + "\" height=\"" + num(area.py(y.low) - top) + "\"/>\n";
  }
  out += "</g>\n";
  const std::vector<Marker> m = markers(r);
  for (size_t i = 0; i < m.size(); ++i) {
    const double px = area.px(x.at(m[i].value_us));
    out += line(px, kHistogramTop, px, kHistogramTop + kPanelHeight, m[i].colour, m[i].dashed);
    out +=
        text(px + 4, kHistogramTop + 14 + 14.0 * static_cast<double>(i), label(m[i]), m[i].colour);
  }
  if (h.overflow() > 0) {
    out += text(kLeft + kPanelWidth - 6, kHistogramTop + kPanelHeight - 8,
                std::to_string(h.overflow()) + " samples past the last bin (" +
                    figure(us(h.limit_ns())) + " us)",
                "#333", "end");
  }
  return out;
}

std::string series_panel(const LatencyReport& r) {
  const std::vector<int64_t>& v = r.samples;
  const SampleSummary& s = r.summary;
  double top_us = us(s.max_ns);
  if (r.plan.budget_ns > 0) top_us = std::max(top_us, us(r.plan.budget_ns));
  const Ticks x = nice_ticks(0.0, static_cast<double>(std::max<size_t>(v.size(), 2) - 1), 8);
  const Scale y = time_scale(us(s.min_ns) * 0.98, top_us * 1.02);
  const PlotArea area(kLeft, kSeriesTop, kPanelWidth, kPanelHeight, x, y.ticks);
  const std::string what = r.has_can ? "latency [us]" : "step time [us]";
  std::string out =
      area.axes(r.has_can ? "answered exchange" : "measured step", what + (y.log ? " (log)" : ""));
  if (v.size() <= static_cast<size_t>(kPanelWidth)) {
    // Fewer samples than pixel columns: each one a point of a line.
    std::vector<double> xs, values;
    for (size_t i = 0; i < v.size(); ++i) {
      xs.push_back(static_cast<double>(i));
      values.push_back(y.at(us(v[i])));
    }
    out += area.polyline(xs, values, "#4878b0", "samples");
  } else {
    // One vertical stroke per pixel column, from the smallest to the largest sample in it.
    const size_t columns = static_cast<size_t>(kPanelWidth);
    std::string path;
    for (size_t c = 0; c < columns; ++c) {
      const size_t begin = c * v.size() / columns, end = (c + 1) * v.size() / columns;
      if (begin >= end) continue;
      const auto range = std::minmax_element(v.begin() + static_cast<std::ptrdiff_t>(begin),
                                             v.begin() + static_cast<std::ptrdiff_t>(end));
      const double px = area.px(static_cast<double>(begin + end - 1) / 2.0);
      const double low = area.py(y.at(us(*range.first))), high = area.py(y.at(us(*range.second)));
      path += "M" + num(px) + "," + num(low + 0.5) + "V" + num(high - 0.5);
    }
    out += "<path class=\"series\" fill=\"none\" stroke=\"#4878b0\" stroke-width=\"1\" d=\"" +
           path + "\"/>\n";
  }
  const std::vector<Marker> m = markers(r);
  std::vector<double> ys;
  for (const Marker& marker : m) ys.push_back(area.py(y.at(marker.value_us)) + 4);
  // Sorted by value the labels go up the panel; the budget may sit anywhere among them.
  std::vector<size_t> order(m.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return ys[a] > ys[b]; });
  std::vector<double> sorted_y;
  for (size_t i : order) sorted_y.push_back(ys[i]);
  sorted_y = spread_upwards(sorted_y, 13);
  for (size_t k = 0; k < order.size(); ++k) {
    const Marker& marker = m[order[k]];
    const double py = area.py(y.at(marker.value_us));
    out += line(kLeft, py, kLeft + kPanelWidth, py, marker.colour, marker.dashed);
    out += text(kLeft + kPanelWidth + 6, sorted_y[k], label(marker), marker.colour);
  }
  return out;
}

}  // namespace

std::string latency_svg(const LatencyReport& r) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" +
         num(kHeight) + "\" viewBox=\"0 0 " + num(kWidth) + " " + num(kHeight) +
         "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // The path's tail when it is long: the title stays on the page.
  std::string model = r.plan.arguments.model;
  if (model.size() > 60) model = "..." + model.substr(model.size() - 57);
  out += "<text x=\"" + num(kLeft) + "\" y=\"28\" font-size=\"16\" font-weight=\"bold\">" +
         xml_escaped("flipnet-latency: " + model) + "</text>\n";
  const SampleSummary& s = r.summary;
  char line_text[400];
  std::snprintf(
      line_text, sizeof line_text,
      "%s: %zu %s after %zu warm-up; %lld page faults, %llu heap calls",
      r.has_can ? ("on " + r.plan.arguments.can + ", sensor frame to actuator frame").c_str()
                : "Policy::step",
      s.count, r.has_can ? "answered exchanges" : "steps", r.warmup,
      static_cast<long long>(r.faults.total()), static_cast<unsigned long long>(r.heap.total()));
  out += "<text x=\"" + num(kLeft) + "\" y=\"50\">" + xml_escaped(line_text) + "</text>\n";
  std::snprintf(line_text, sizeof line_text,
                "min %.3f  p50 %.3f  p90 %.3f  p99 %.3f  p99.9 %.3f  max %.3f  mean %.3f  "
                "stddev %.3f (us)",
                us(s.min_ns), us(s.p50_ns), us(s.p90_ns), us(s.p99_ns), us(s.p999_ns), us(s.max_ns),
                s.mean_ns * 1e-3, s.stddev_ns * 1e-3);
  out += "<text x=\"" + num(kLeft) + "\" y=\"68\">" + xml_escaped(line_text) + "</text>\n";
  std::snprintf(line_text, sizeof line_text, "%s, %s; %s build, %s kernels; %s",
                r.machine.cpu.c_str(), r.machine.kernel.c_str(), r.build.target.c_str(),
                r.model.kernels.c_str(), r.machine.date.c_str());
  out += "<text x=\"" + num(kLeft) + "\" y=\"86\" fill=\"#555\">" + xml_escaped(line_text) +
         "</text>\n";
  out += histogram_panel(r);
  out += series_panel(r);
  return out + "</svg>\n";
}

}  // namespace flipnet::tools::latency

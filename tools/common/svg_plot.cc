#include "tools/common/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flipnet::tools {
namespace {

std::string format(const char* pattern, double a) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, a);
  return text;
}

std::string tick_label(double value, double step) {
  if (std::fabs(value) < step * 1e-9) value = 0.0;  // no "-0" or "1e-17"
  return format("%g", value);
}

}  // namespace

Ticks nice_ticks(double low, double high, int target_count) {
  if (!(high > low)) {
    const double pad = std::max(std::fabs(low) * 0.1, 1e-3);
    low -= pad;
    high += pad;
  }
  const double raw = (high - low) / std::max(target_count, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * magnitude;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  }
  Ticks t;
  t.step = step;
  t.low = std::floor(low / step) * step;
  t.high = std::ceil(high / step) * step;
  for (double v = t.low; v <= t.high + step * 1e-9; v += step) t.values.push_back(v);
  return t;
}

double PlotArea::px(double x) const {
  return left_ + (x - x_.low) / (x_.high - x_.low) * width_;
}

double PlotArea::py(double y) const {
  return top_ + height_ - (y - y_.low) / (y_.high - y_.low) * height_;
}

std::string PlotArea::axes(const std::string& x_label, const std::string& y_label) const {
  std::string s = "<g class=\"axes\" font-size=\"11\" fill=\"#333\">\n";
  s += "<rect x=\"" + format("%.2f", left_) + "\" y=\"" + format("%.2f", top_) + "\" width=\"" +
       format("%.2f", width_) + "\" height=\"" + format("%.2f", height_) +
       "\" fill=\"none\" stroke=\"#888\"/>\n";
  const bool x_labelled = x_.labels.size() == x_.values.size();
  for (size_t i = 0; i < x_.values.size(); ++i) {
    const double v = x_.values[i];
    const std::string x = format("%.2f", px(v));
    s += "<line x1=\"" + x + "\" y1=\"" + format("%.2f", top_) + "\" x2=\"" + x + "\" y2=\"" +
         format("%.2f", top_ + height_) + "\" stroke=\"#eee\"/>\n";
    s += "<text x=\"" + x + "\" y=\"" + format("%.2f", top_ + height_ + 14) +
         "\" text-anchor=\"middle\">" +
         (x_labelled ? xml_escaped(x_.labels[i]) : tick_label(v, x_.step)) + "</text>\n";
  }
  const bool y_labelled = y_.labels.size() == y_.values.size();
  for (size_t i = 0; i < y_.values.size(); ++i) {
    const double v = y_.values[i];
    const std::string y = format("%.2f", py(v));
    s += "<line x1=\"" + format("%.2f", left_) + "\" y1=\"" + y + "\" x2=\"" +
         format("%.2f", left_ + width_) + "\" y2=\"" + y + "\" stroke=\"#eee\"/>\n";
    s += "<text x=\"" + format("%.2f", left_ - 6) + "\" y=\"" + format("%.2f", py(v) + 4) +
         "\" text-anchor=\"end\">" +
         (y_labelled ? xml_escaped(y_.labels[i]) : tick_label(v, y_.step)) + "</text>\n";
  }
  s += "<text x=\"" + format("%.2f", left_ + width_ / 2) + "\" y=\"" +
       format("%.2f", top_ + height_ + 30) + "\" text-anchor=\"middle\">" + xml_escaped(x_label) +
       "</text>\n";
  const std::string cy = format("%.2f", top_ + height_ / 2);
  s += "<text x=\"" + format("%.2f", left_ - 52) + "\" y=\"" + cy +
       "\" text-anchor=\"middle\" transform=\"rotate(-90 " + format("%.2f", left_ - 52) + " " + cy +
       ")\">" + xml_escaped(y_label) + "</text>\n";
  return s + "</g>\n";
}

std::string PlotArea::polyline(const std::vector<double>& xs, const std::vector<double>& ys,
                               const std::string& colour, const std::string& series) const {
  std::string points;
  for (size_t i = 0; i < xs.size() && i < ys.size(); ++i) {
    if (i > 0) points += ' ';
    points += format("%.2f", px(xs[i])) + "," + format("%.2f", py(ys[i]));
  }
  return "<polyline class=\"series\" data-series=\"" + xml_escaped(series) +
         "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.5\" points=\"" + points +
         "\"/>\n";
}

std::string PlotArea::dots(const std::vector<double>& xs, const std::vector<double>& ys,
                           const std::string& colour) const {
  std::string s = "<g fill=\"" + colour + "\" fill-opacity=\"0.25\">\n";
  for (size_t i = 0; i < xs.size() && i < ys.size(); ++i)
    s += "<circle cx=\"" + format("%.2f", px(xs[i])) + "\" cy=\"" + format("%.2f", py(ys[i])) +
         "\" r=\"1.6\"/>\n";
  return s + "</g>\n";
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

}  // namespace flipnet::tools

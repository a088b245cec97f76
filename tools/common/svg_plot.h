// A minimal hand-written SVG plotting kit for flipnet-sim's trace and flipnet-latency's figure:
// there is no Debian library for writing SVG, and a few elements (rect, line, polyline, circle,
// text) are all these plots need. Standard library only, so the firmware-side tools can use it.
#pragma once

#include <string>
#include <vector>

namespace flipnet::tools {

// Tick values at a 1, 2 or 5 x 10^k spacing covering [low, high] (widened when empty).
struct Ticks {
  double low = 0.0;
  double high = 1.0;
  double step = 0.1;
  std::vector<double> values;
  std::vector<std::string> labels;  // one per value to print instead of the value (a log axis)
};
Ticks nice_ticks(double low, double high, int target_count = 5);

// A panel: a pixel rectangle and the data range it shows.
class PlotArea {
 public:
  PlotArea(double left, double top, double width, double height, Ticks x, Ticks y)
      : left_(left), top_(top), width_(width), height_(height), x_(x), y_(y) {}

  // Frame, grid lines, tick labels and both axis labels.
  std::string axes(const std::string& x_label, const std::string& y_label) const;
  std::string polyline(const std::vector<double>& xs, const std::vector<double>& ys,
                       const std::string& colour, const std::string& series) const;
  std::string dots(const std::vector<double>& xs, const std::vector<double>& ys,
                   const std::string& colour) const;

  // Data to pixel coordinates, for elements drawn by the caller.
  double px(double x) const;
  double py(double y) const;

 private:
  double left_, top_, width_, height_;
  Ticks x_, y_;
};

// Text with &, <, > and " replaced by entities.
std::string xml_escaped(const std::string& text);

}  // namespace flipnet::tools

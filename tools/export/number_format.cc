#include "tools/export/number_format.h"

#include <cstdio>
#include <cstdlib>

namespace flipnet::tools {

std::string format_number(double value) {
  char buffer[40];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string format_float(float value) {
  char buffer[40];
  for (int precision = 6; precision <= 9; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, static_cast<double>(value));
    if (std::strtof(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string format_list(const std::vector<double>& values, size_t limit, bool as_float) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) {
    if (values.size() > limit && i == limit / 2) {
      out += "... (" + std::to_string(values.size() - limit) + " more), ";
      i = values.size() - limit / 2 - 1;
      continue;
    }
    out += as_float ? format_float(static_cast<float>(values[i])) : format_number(values[i]);
    if (i + 1 < values.size()) out += ", ";
  }
  return out + "]";
}

}  // namespace flipnet::tools

#include "tools/common/number_text.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

// What is wrong with `text` as a finite number ("" when nothing is), and the value.
std::string number_problem(const std::string& text, double* value) {
  if (text.empty()) return "empty value";
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || text.front() == ' ' || text.front() == '\t' ||
      !std::isfinite(*value) || errno == ERANGE)
    return "'" + text + "' is not a finite number";
  return "";
}

}  // namespace

double parse_number(const std::string& text, const std::string& flag) {
  double value = 0.0;
  const std::string problem = number_problem(text, &value);
  if (!problem.empty()) throw ToolError(flag + ": " + problem);
  return value;
}

std::vector<double> parse_number_list(const std::string& text, const std::string& flag) {
  std::vector<double> values;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
    if (start > 0) {
      const size_t first = item.find_first_not_of(" \t");
      item.erase(0, first == std::string::npos ? item.size() : first);
    }
    double value = 0.0;
    const std::string problem = number_problem(item, &value);
    if (!problem.empty()) {
      const std::string where =
          text.find(',') == std::string::npos
              ? ""
              : " (item " + std::to_string(values.size() + 1) + " of '" + text + "')";
      throw ToolError(flag + ": " + problem + where);
    }
    values.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return values;
}

uint64_t parse_count(const std::string& text, const std::string& flag, uint64_t min, uint64_t max) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    throw ToolError(flag + ": not a whole number: '" + text + "'");
  errno = 0;
  const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE || value < min || value > max)
    throw ToolError(flag + ": " + text + " is out of range (" + std::to_string(min) + " to " +
                    std::to_string(max) + ")");
  return value;
}

void check_range(int64_t value, int64_t low, int64_t high, const char* flag, const char* unit) {
  if (value < low || value > high)
    throw ToolError(std::string(flag) + " " + std::to_string(value) + ": must be " +
                    std::to_string(low) + " to " + std::to_string(high) + unit);
}

std::string shortest_text(double value) {
  char text[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

}  // namespace flipnet::tools

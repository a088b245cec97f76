#include "tools/sim/number_text.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "tools/common/tool_error.h"

namespace flipnet::tools::sim {

double parse_number(const std::string& text, const std::string& flag) {
  if (text.empty()) throw ToolError(flag + ": empty value");
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || text.front() == ' ')
    throw ToolError(flag + ": not a number: '" + text + "'");
  if (!std::isfinite(value) || errno == ERANGE)
    throw ToolError(flag + ": '" + text + "' is not a finite number");
  return value;
}

std::vector<double> parse_number_list(const std::string& text, const std::string& flag) {
  std::vector<double> values;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    values.push_back(parse_number(text.substr(start, comma - start), flag));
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

std::string shortest_text(double value) {
  char text[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

}  // namespace flipnet::tools::sim

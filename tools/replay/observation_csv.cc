#include "tools/replay/observation_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && is_space(s[b])) ++b;
  while (e > b && is_space(s[e - 1])) --e;
  return s.substr(b, e - b);
}

}  // namespace

ObservationCsv::ObservationCsv(std::istream& in, std::string name, size_t width)
    : in_(in), name_(std::move(name)), width_(width) {}

bool ObservationCsv::next(std::vector<float>& values) {
  while (std::getline(in_, text_)) {
    ++line_;
    const std::string line = trim(text_);
    if (line.empty() || line[0] == '#') continue;
    values.clear();
    size_t start = 0;
    while (true) {
      const size_t comma = line.find(',', start);
      const std::string field =
          trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      const std::string where =
          name_ + ":" + std::to_string(line_) + ": field " + std::to_string(values.size() + 1);
      if (field.empty()) throw ToolError(where + ": empty value");
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(field.c_str(), &end);
      if (end != field.c_str() + field.size())
        throw ToolError(where + ": not a number: '" + field + "'");
      if (!std::isfinite(v)) throw ToolError(where + ": value is NaN or infinite: '" + field + "'");
      if (errno == ERANGE && std::fabs(v) > 1.0)
        throw ToolError(where + ": value out of range: '" + field + "'");
      const float f = static_cast<float>(v);
      if (!std::isfinite(f)) throw ToolError(where + ": value overflows float32: '" + field + "'");
      values.push_back(f);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (values.size() != width_) {
      throw ToolError(name_ + ":" + std::to_string(line_) + ": expected " + std::to_string(width_) +
                      " values (the model's obs_dim), found " + std::to_string(values.size()));
    }
    return true;
  }
  if (in_.bad()) throw ToolError(name_ + ": read error after line " + std::to_string(line_));
  return false;
}

}  // namespace flipnet::tools

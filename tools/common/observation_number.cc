#include "tools/common/observation_number.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "tools/common/csv_fields.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

size_t digits_from(const std::string& s, size_t i) {
  while (i < s.size() && is_digit(s[i])) ++i;
  return i;
}

bool equals_ignoring_case(const std::string& s, size_t from, const char* word) {
  size_t i = from;
  for (; *word != '\0'; ++word, ++i) {
    if (i >= s.size() || (s[i] | 0x20) != *word) return false;
  }
  return i == s.size();
}

}  // namespace

NumberSyntax number_syntax(const std::string& s) {
  size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  if (equals_ignoring_case(s, i, "nan") || equals_ignoring_case(s, i, "inf") ||
      equals_ignoring_case(s, i, "infinity"))
    return NumberSyntax::kNonFinite;
  const size_t integer_end = digits_from(s, i);
  bool any_digit = integer_end > i;
  i = integer_end;
  if (i < s.size() && s[i] == '.') {
    const size_t fraction_end = digits_from(s, i + 1);
    any_digit = any_digit || fraction_end > i + 1;
    i = fraction_end;
  }
  if (!any_digit) return NumberSyntax::kNone;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    size_t e = i + 1;
    if (e < s.size() && (s[e] == '+' || s[e] == '-')) ++e;
    const size_t exponent_end = digits_from(s, e);
    if (exponent_end == e) return NumberSyntax::kNone;
    i = exponent_end;
  }
  return i == s.size() ? NumberSyntax::kFinite : NumberSyntax::kNone;
}

float observation_value(const std::string& field, const std::string& where) {
  const NumberSyntax syntax = number_syntax(field);
  if (syntax == NumberSyntax::kNonFinite)
    throw ToolError(where + ": value is NaN or infinite: '" + shown(field) + "'");
  if (syntax == NumberSyntax::kNone)
    throw ToolError(where + ": not a number: '" + shown(field) + "'");
  errno = 0;
  // The tools never call setlocale, so strtod reads '.' as the decimal point.
  const double v = std::strtod(field.c_str(), nullptr);
  if (errno == ERANGE && std::fabs(v) > 1.0)
    throw ToolError(where + ": value out of range: '" + shown(field) + "'");
  const auto f = static_cast<float>(v);
  if (!std::isfinite(f))
    throw ToolError(where + ": value overflows float32: '" + shown(field) + "'");
  return f;
}

}  // namespace flipnet::tools

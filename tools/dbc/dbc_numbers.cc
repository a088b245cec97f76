#include "tools/dbc/dbc_numbers.h"

#include <charconv>
#include <cmath>

namespace flipnet::tools {
namespace {

// from_chars refuses a leading '+', which DBC writers do emit ("+1.5"); it is dropped here once.
std::string_view without_plus(const std::string& word) {
  std::string_view view(word);
  if (view.size() > 1 && view[0] == '+' && view[1] != '-' && view[1] != '+') view.remove_prefix(1);
  return view;
}

bool all_digits(std::string_view view) {
  if (view.empty()) return false;
  for (const char c : view)
    if (c < '0' || c > '9') return false;
  return true;
}

}  // namespace

std::optional<uint64_t> parse_dbc_unsigned(const std::string& word) {
  const std::string_view view = without_plus(word);
  if (!all_digits(view)) return std::nullopt;
  uint64_t value = 0;
  const auto [end, error] = std::from_chars(view.data(), view.data() + view.size(), value);
  if (error != std::errc() || end != view.data() + view.size()) return std::nullopt;
  return value;
}

std::optional<int64_t> parse_dbc_integer(const std::string& word) {
  const std::string_view view = without_plus(word);
  const std::string_view digits = !view.empty() && view[0] == '-' ? view.substr(1) : view;
  if (!all_digits(digits)) return std::nullopt;
  int64_t value = 0;
  const auto [end, error] = std::from_chars(view.data(), view.data() + view.size(), value);
  if (error != std::errc() || end != view.data() + view.size()) return std::nullopt;
  return value;
}

std::optional<double> parse_dbc_number(const std::string& word) {
  const std::string_view view = without_plus(word);
  // from_chars also takes "inf", "nan" and "infinity": a DBC number starts with a digit or '.'
  // after its sign.
  const size_t first = !view.empty() && view[0] == '-' ? 1 : 0;
  if (first >= view.size() || !((view[first] >= '0' && view[first] <= '9') || view[first] == '.'))
    return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(view.data(), view.data() + view.size(), value);
  if (error != std::errc() || end != view.data() + view.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

}  // namespace flipnet::tools

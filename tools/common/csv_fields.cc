#include "tools/common/csv_fields.h"

#include <cstdio>

namespace flipnet::tools {

bool is_blank(char c) {
  return c == ' ' || c == '\t';
}

std::string trim_blanks(const std::string& text) {
  size_t begin = 0, end = text.size();
  while (begin < end && is_blank(text[begin])) ++begin;
  while (end > begin && is_blank(text[end - 1])) --end;
  return text.substr(begin, end - begin);
}

std::vector<std::string> split_fields(const std::string& line, Delimiter delimiter,
                                      bool leading_empty_field) {
  std::vector<std::string> fields;
  if (delimiter == Delimiter::kComma) {
    size_t start = 0;
    while (true) {
      const size_t comma = line.find(',', start);
      fields.push_back(
          trim_blanks(line.substr(start, comma == std::string::npos ? comma : comma - start)));
      if (comma == std::string::npos) return fields;
      start = comma + 1;
    }
  }
  if (leading_empty_field && !line.empty() && is_blank(line[0])) fields.emplace_back();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

size_t count_fields(const std::string& line, Delimiter delimiter) {
  size_t count = 0;
  if (delimiter == Delimiter::kComma) {
    for (char c : line) count += c == ',';
    return count + 1;
  }
  for (size_t i = 0; i < line.size(); ++i)
    count += !is_blank(line[i]) && (i == 0 || is_blank(line[i - 1]));
  return count;
}

std::string listed(const std::vector<std::string>& fields) {
  // A header of a model's worth of names is a few dozen; past that the count says enough.
  constexpr size_t kMaxListed = 16;
  std::string out;
  for (size_t i = 0; i < fields.size() && i < kMaxListed; ++i)
    out += (out.empty() ? "" : ", ") + shown(fields[i]);
  if (fields.size() > kMaxListed)
    out += ", ... (" + std::to_string(fields.size() - kMaxListed) + " more)";
  return out;
}

std::string shown(const std::string& text) {
  constexpr size_t kMaxShown = 40;
  std::string out;
  for (size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c > 0x7E || c == '\'' || c == '\\') {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", c);
      out += escaped;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (text.size() > kMaxShown) out += "...";
  return out;
}

}  // namespace flipnet::tools

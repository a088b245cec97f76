#include "tests/support/minimal_xml.h"

#include <cctype>

namespace flipnet::testing {
namespace {

bool name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' ||
         c == '.';
}

bool entities_ok(const std::string& text) {
  for (size_t i = text.find('&'); i != std::string::npos; i = text.find('&', i + 1)) {
    const size_t end = text.find(';', i);
    if (end == std::string::npos || end - i > 6) return false;
  }
  return text.find('<') == std::string::npos;
}

}  // namespace

XmlSummary summarize_xml(const std::string& text) {
  XmlSummary s;
  std::vector<std::string> open;
  size_t i = 0;
  auto fail = [&](const std::string& why) {
    s.error = why + " at offset " + std::to_string(i);
    return s;
  };
  if (text.compare(0, 5, "<?xml") == 0) i = text.find("?>") + 2;
  while (i < text.size()) {
    const size_t lt = text.find('<', i);
    const std::string chars = text.substr(i, lt == std::string::npos ? std::string::npos : lt - i);
    if (!entities_ok(chars)) return fail("bad text");
    if (open.empty() && chars.find_first_not_of(" \n\r\t") != std::string::npos)
      return fail("text outside the root");
    if (lt == std::string::npos) break;
    i = lt;
    if (text.compare(i, 4, "<!--") == 0) {
      i = text.find("-->", i);
      if (i == std::string::npos) return fail("unclosed comment");
      i += 3;
      continue;
    }
    const bool closing = text.compare(i, 2, "</") == 0;
    size_t p = i + (closing ? 2 : 1);
    const size_t name_start = p;
    while (p < text.size() && name_char(text[p])) ++p;
    const std::string name = text.substr(name_start, p - name_start);
    if (name.empty()) return fail("element without a name");
    if (closing) {
      if (open.empty() || open.back() != name) return fail("mismatched </" + name + ">");
      open.pop_back();
      if (p >= text.size() || text[p] != '>') return fail("bad closing tag");
      i = p + 1;
      continue;
    }
    if (open.empty() && !s.root.empty()) return fail("second root element");
    if (s.root.empty()) s.root = name;
    ++s.element_counts[name];
    while (true) {  // attributes
      while (p < text.size() && std::isspace(static_cast<unsigned char>(text[p]))) ++p;
      if (p >= text.size()) return fail("unterminated tag");
      if (text[p] == '>' || text.compare(p, 2, "/>") == 0) break;
      const size_t attr_start = p;
      while (p < text.size() && name_char(text[p])) ++p;
      const std::string attr = text.substr(attr_start, p - attr_start);
      if (attr.empty() || p + 1 >= text.size() || text[p] != '=' || text[p + 1] != '"')
        return fail("bad attribute in <" + name + ">");
      const size_t end = text.find('"', p + 2);
      if (end == std::string::npos) return fail("unterminated attribute");
      const std::string value = text.substr(p + 2, end - p - 2);
      if (!entities_ok(value)) return fail("bad attribute value");
      if (name == "polyline" && attr == "points") s.polyline_points.push_back(value);
      p = end + 1;
    }
    if (text[p] == '>') {
      open.push_back(name);
      i = p + 1;
    } else {
      i = p + 2;
    }
  }
  if (!open.empty()) return fail("unclosed <" + open.back() + ">");
  if (s.root.empty()) return fail("no root element");
  return s;
}

}  // namespace flipnet::testing

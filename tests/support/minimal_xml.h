// Just enough of an XML reader to prove a hand-written SVG is well formed: a prolog, comments,
// elements with quoted attributes, text with entities. It counts the elements by name and reports
// the first problem.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace flipnet::testing {

struct XmlSummary {
  std::string error;  // empty when well formed
  std::string root;
  std::map<std::string, int> element_counts;
  std::vector<std::string> polyline_points;  // the points attribute of each <polyline>
};

XmlSummary summarize_xml(const std::string& text);

}  // namespace flipnet::testing

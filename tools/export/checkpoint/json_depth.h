// A bound on JSON nesting, checked in one pass over the text before a document tree is built:
// nlohmann's tree of 20 M nested arrays takes gigabytes, and a config needs a depth of 2.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace flipnet::tools {

// Throws ToolError "WHERE: JSON nests deeper than N ...; the limit is N" if some '[' or '{'
// outside a string opens level `max_depth` + 1. Says nothing about validity otherwise.
void check_json_depth(const std::vector<uint8_t>& text, size_t max_depth, const std::string& where);

}  // namespace flipnet::tools

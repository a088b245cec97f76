// Numbers as the command line spells them and as reports print them. Every parse error is a
// ToolError naming the flag and the text.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flipnet::tools::sim {

// A finite decimal number, the whole text (e.g. "0.1", "-2e-3").
double parse_number(const std::string& text, const std::string& flag);
// "a,b,c": one or more finite numbers.
std::vector<double> parse_number_list(const std::string& text, const std::string& flag);
// A whole number in [min, max], digits only.
uint64_t parse_count(const std::string& text, const std::string& flag, uint64_t min, uint64_t max);

// The shortest "%.Ng" text that reads back as exactly `value` ("0.1", not 0.10000000000000001).
std::string shortest_text(double value);

}  // namespace flipnet::tools::sim

// Numbers as the command line spells them and as reports print them: the one parser of number
// flags the tools share. Every error is a ToolError naming the flag and the text.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flipnet::tools {

// A finite decimal number, the whole text (e.g. "0.1", "-2e-3"); no leading white space.
double parse_number(const std::string& text, const std::string& flag);
// "a,b,c": one or more finite numbers, each spelled as parse_number takes it, white space after a
// comma allowed ("1, 2"). In a list of several, an error names the item: "(item 2 of '1,x,3')".
std::vector<double> parse_number_list(const std::string& text, const std::string& flag);
// A whole number in [min, max], digits only.
uint64_t parse_count(const std::string& text, const std::string& flag, uint64_t min, uint64_t max);

// A number the command line parser already read, checked against [low, high]:
// "FLAG VALUE: must be LOW to HIGH UNIT" (`unit` with its leading space, or "").
void check_range(int64_t value, int64_t low, int64_t high, const char* flag, const char* unit);

// The shortest "%.Ng" text that reads back as exactly `value` ("0.1", not 0.10000000000000001).
std::string shortest_text(double value);

}  // namespace flipnet::tools

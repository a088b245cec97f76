// One observation value: the number syntax of docs/replay.md (decimal, optional sign, point and
// exponent) read to float32, or a ToolError that says why it is not one.
#pragma once

#include <string>

namespace flipnet::tools {

enum class NumberSyntax {
  kFinite,     // [+-] digits [. digits] [e|E [+-] digits], or [+-] . digits [e ...]
  kNonFinite,  // [+-] nan, inf or infinity, in any case
  kNone,
};

NumberSyntax number_syntax(const std::string& field);

// `field` as float32; throws ToolError "WHERE: ..." for anything but a finite number that fits.
float observation_value(const std::string& field, const std::string& where);

}  // namespace flipnet::tools

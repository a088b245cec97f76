#include "tools/dbc/dbc_error.h"

#include "tools/common/printable_text.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools {

std::string dbc_message(const std::string& file, int line, const std::string& what,
                        const std::string& near) {
  std::string text = file + ":" + std::to_string(line) + ": " + what;
  // A whole 1,000-character VAL_TABLE_ line would bury the message; 40 characters locate it.
  if (!near.empty()) text += " (near '" + printable(near, 40) + "')";
  return text;
}

std::string dbc_hex(uint64_t value) {
  static const char kDigits[] = "0123456789ABCDEF";
  std::string digits;
  do {
    digits.insert(digits.begin(), kDigits[value % 16]);
    value /= 16;
  } while (value != 0);
  return "0x" + digits;
}

void throw_dbc_error(const std::string& file, int line, const std::string& what,
                     const std::string& near) {
  throw ToolError(dbc_message(file, line, what, near));
}

void throw_dbc_limit(const std::string& file, int line, const std::string& what, uint64_t value,
                     uint64_t limit) {
  throw ToolError(dbc_message(
      file, line, what + ": " + std::to_string(value) + "; the limit is " + std::to_string(limit)));
}

}  // namespace flipnet::tools

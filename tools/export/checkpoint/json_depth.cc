#include "tools/export/checkpoint/json_depth.h"

#include "tools/common/tool_error.h"

namespace flipnet::tools {

void check_json_depth(const std::vector<uint8_t>& text, size_t max_depth,
                      const std::string& where) {
  size_t depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const uint8_t c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;  // the escaped character, '"' included
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) {
        throw ToolError(where + ": JSON nests deeper than " + std::to_string(max_depth) +
                        " arrays and objects (at byte " + std::to_string(i) + "); the limit is " +
                        std::to_string(max_depth));
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

}  // namespace flipnet::tools

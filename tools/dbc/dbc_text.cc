#include "tools/dbc/dbc_text.h"

#include <cstdint>

#include "tools/common/printable_text.h"

namespace flipnet::tools {

std::string dbc_text_to_utf8(const std::string& bytes) {
  if (is_valid_utf8(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size())) return bytes;
  std::string utf8;
  utf8.reserve(bytes.size() + bytes.size() / 4);
  for (const char c : bytes) {
    const auto byte = static_cast<uint8_t>(c);
    if (byte < 0x80) {
      utf8 += c;
    } else {  // U+0080..U+00FF: two bytes, 110000xx 10xxxxxx
      utf8 += static_cast<char>(0xC0 | (byte >> 6));
      utf8 += static_cast<char>(0x80 | (byte & 0x3F));
    }
  }
  return utf8;
}

}  // namespace flipnet::tools

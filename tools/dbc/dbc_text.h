// Text inside DBC strings (comments, units, value names) arrives in whatever code page the tool
// that wrote the file used: UTF-8 from newer tools, Windows-1252/Latin-1 from CANdb++. The model
// holds UTF-8 only.
#pragma once

#include <string>

namespace flipnet::tools {

// Valid UTF-8 is kept as it is; anything else is read as Latin-1 (each byte one code point), so
// "\xFC" becomes "ü" and no byte is lost. Decided per string: files mix both.
std::string dbc_text_to_utf8(const std::string& bytes);

}  // namespace flipnet::tools

// Untrusted text (pickle strings, zip entry names, JSON keys) shown in error messages: kept
// readable, but never able to inject control sequences into the user's terminal.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace flipnet::tools {

// Strict UTF-8: no overlong forms, no surrogates, nothing above U+10FFFF.
bool is_valid_utf8(const uint8_t* data, size_t size);

// Printable ASCII and (if the whole text is valid UTF-8) non-ASCII characters are kept; quotes,
// backslashes, control bytes and invalid bytes become \xNN. Cut to about `max_length`.
std::string printable(const std::string& text, size_t max_length = 120);

}  // namespace flipnet::tools

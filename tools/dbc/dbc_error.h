// The one shape of every DBC reader message: "FILE:LINE: what is wrong (near 'token')", so an
// editor can jump to the line and the user sees the text the reader choked on.
#pragma once

#include <cstdint>
#include <string>

namespace flipnet::tools {

// "FILE:LINE: what" and, when `near` is not empty, " (near 'near')" with `near` made printable.
std::string dbc_message(const std::string& file, int line, const std::string& what,
                        const std::string& near = "");

// "0x1F0": ids in messages and listings, upper-case digits as CAN tools print them.
std::string dbc_hex(uint64_t value);

// Throws ToolError(dbc_message(...)).
[[noreturn]] void throw_dbc_error(const std::string& file, int line, const std::string& what,
                                  const std::string& near = "");

// The refusal of every reader limit: "FILE:LINE: <what>: <value>; the limit is <limit>".
[[noreturn]] void throw_dbc_limit(const std::string& file, int line, const std::string& what,
                                  uint64_t value, uint64_t limit);

}  // namespace flipnet::tools

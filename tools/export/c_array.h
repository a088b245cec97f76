// --c-array NAME: the blob as a C/C++ header to compile into ECU firmware:
//   alignas(16) static const unsigned char NAME[] = { ... };
//   static const unsigned int NAME_size = <bytes>;
// with an include guard and a comment naming the source, size and CRC. The bytes are exactly the
// .flip blob's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flipnet::tools {

// Throws ToolError unless `name` is a C identifier (letters, digits, '_', not starting with a
// digit) and not a reserved one (leading '_' + capital or double underscore).
void check_c_identifier(const std::string& name);

std::string make_c_array_header(const std::vector<uint8_t>& blob, const std::string& name,
                                const std::string& source);

}  // namespace flipnet::tools

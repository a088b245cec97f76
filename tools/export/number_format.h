// Numbers in messages, metadata and --inspect: the shortest text that reads back to the same
// double (%.17g trimmed), locale-independent so the blob's metadata is byte-reproducible.
#pragma once

#include <string>
#include <vector>

namespace flipnet::tools {

std::string format_number(double value);
// The shortest text that reads back to the same float (for values stored as float32).
std::string format_float(float value);
// "[a, b, c]", eliding the middle past `limit` values; `as_float` formats each with format_float.
std::string format_list(const std::vector<double>& values, size_t limit = 16,
                        bool as_float = false);

}  // namespace flipnet::tools

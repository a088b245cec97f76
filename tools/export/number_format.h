// Numbers in messages, metadata and --inspect: the shortest text that reads back to the same
// double (%.17g trimmed), locale-independent so the blob's metadata is byte-reproducible.
#pragma once

#include <string>
#include <vector>

namespace flipnet::tools {

std::string format_number(double value);
// "[a, b, c]", eliding the middle past `limit` values.
std::string format_list(const std::vector<double>& values, size_t limit = 16);

}  // namespace flipnet::tools

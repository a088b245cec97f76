// One line of an observation file cut into fields, by the delimiter rule of docs/replay.md: a
// comma (fields trimmed of spaces and tabs), or runs of spaces and tabs. And a field as an error
// message shows it.
#pragma once

#include <string>
#include <vector>

namespace flipnet::tools {

enum class Delimiter { kComma, kBlanks };

bool is_blank(char c);
std::string trim_blanks(const std::string& text);

// `line` has no line end. With kBlanks, leading blanks are dropped unless `leading_empty_field`
// asks for them to count as an empty first field (pandas' to_csv(sep=' ') writes its unnamed
// index so); kComma keeps every field, empty ones included.
std::vector<std::string> split_fields(const std::string& line, Delimiter delimiter,
                                      bool leading_empty_field);

// How many fields split_fields(line, delimiter, false) returns, without making them.
size_t count_fields(const std::string& line, Delimiter delimiter);

// "a, b, c": the fields as a message lists them, each shown(), the first 16 only.
std::string listed(const std::vector<std::string>& fields);

// Control bytes, quotes, backslashes and bytes above 0x7E as \xNN, cut to 40 characters: a field
// in a message can neither flood nor drive the user's terminal.
std::string shown(const std::string& text);

}  // namespace flipnet::tools

// The words that start a DBC statement. The reader needs the full list, not just the statements
// it reads: a keyword at the start of a line ends a statement whose ';' is missing, and a word
// that is not a keyword where a statement should start is an error rather than skipped.
#pragma once

#include <string>

namespace flipnet::tools {

bool is_dbc_keyword(const std::string& word);

}  // namespace flipnet::tools

// First pass of the DBC reader: bytes to tokens, with the line each starts on. The DBC grammar is
// free-form (newlines are white space), but real files are written line by line, and both the
// error messages and the missing-';' tolerance (dbc_cursor.h) need the lines.
#pragma once

#include <string>
#include <vector>

namespace flipnet::tools {

enum class DbcTokenKind {
  kWord,         // a run of [A-Za-z0-9_.+-]: names, numbers, "1+" of "@1+", "3-5" of SG_MUL_VAL_
  kString,       // "...", unescaped and converted to UTF-8 (dbc_lexer.cc)
  kPunctuation,  // one of : ; | @ ( ) [ ] ,
  kEnd,          // after the last token
};

struct DbcToken {
  DbcTokenKind kind = DbcTokenKind::kEnd;
  std::string text;
  int line = 0;
  bool starts_line = false;  // the first token on its line
};

// Skips a UTF-8 byte order mark, white space and // comments; CR LF, LF and a lone CR each end a
// line; inside strings \" is a quote, \\ a backslash, CR LF becomes LF. Always ends with one
// kEnd token. Throws ToolError "FILE:LINE: ..." for a character outside strings that no DBC
// token has and for a string that never ends.
std::vector<DbcToken> tokenize_dbc(const std::string& text, const std::string& file);

// The words that start a DBC statement. The reader needs the full list, not just the statements
// it reads: a keyword at the start of a line ends a statement whose ';' is missing, and a word
// that is not a keyword where a statement should start is an error rather than skipped.
bool is_dbc_keyword(const std::string& word);

}  // namespace flipnet::tools

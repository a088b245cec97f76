// The DBC reader's tokens, read one at a time as the parser asks for them (so memory stays a
// small multiple of the file whatever it holds), each with the line it starts on. The DBC grammar
// is free-form (newlines are white space), but real files are written line by line, and both the
// error messages and the missing-';' tolerance (dbc_cursor.h) need the lines.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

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
// line; inside strings \" is a quote, \\ a backslash, CR LF becomes LF. Throws ToolError
// "FILE:LINE: ..." for a character outside strings that no DBC token has, for a string that never
// ends, and (from the constructor, before any token) for a line longer than kMaxDbcLineBytes.
class DbcLexer {
 public:
  // `text` must outlive the lexer; `file` only names it in messages.
  DbcLexer(std::string_view text, const std::string& file);

  // The next token; kEnd at the end of the text and on every call after.
  DbcToken next();

 private:
  bool take_line_break();
  bool skip_space_and_comments();
  std::string read_string();

  std::string_view text_;
  const std::string& file_;
  size_t pos_ = 0;
  int line_ = 1;
  int last_token_line_ = 0;
};

// The words that start a DBC statement. The reader needs the full list, not just the statements
// it reads: a keyword at the start of a line ends a statement whose ';' is missing, and a word
// that is not a keyword where a statement should start is an error rather than skipped.
bool is_dbc_keyword(const std::string& word);

}  // namespace flipnet::tools

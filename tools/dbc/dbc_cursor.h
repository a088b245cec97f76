// The parser's view of the tokens: typed "expect" reads that throw "FILE:LINE: expected ...
// (near 'token')" at the token that is wrong, and the end-of-statement rule. Tokens are lexed as
// they are asked for and dropped once read, so at most two are held at a time.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "tools/dbc/dbc_lexer.h"

namespace flipnet::tools {

class DbcCursor {
 public:
  // `text` must outlive the cursor.
  DbcCursor(std::string_view text, std::string file);
  DbcCursor(const DbcCursor&) = delete;  // the lexer refers to file_
  DbcCursor& operator=(const DbcCursor&) = delete;

  const std::string& file() const { return file_; }
  // The token `ahead` places on (0 or 1); the reference is valid until the next next().
  const DbcToken& peek(size_t ahead = 0) const;
  DbcToken next();
  bool at_end() const { return peek().kind == DbcTokenKind::kEnd; }

  bool peek_punctuation(char c) const;
  bool accept_punctuation(char c);  // consumes it if it is next
  bool peek_word(const char* word) const;
  bool accept_word(const char* word);

  // Each reads one token of the kind and throws "expected <what>" otherwise. `what` names the
  // element in the user's terms ("the message id", "':' after the signal name").
  void expect_punctuation(char c, const std::string& what);
  std::string expect_word(const std::string& what);
  std::string expect_name(const std::string& what);  // [A-Za-z0-9_]+
  std::string expect_string(const std::string& what);
  uint64_t expect_unsigned(const std::string& what, uint64_t max);
  int64_t expect_integer(const std::string& what);
  double expect_number(const std::string& what);

  // A statement ends at ';'. A DBC keyword starting a line, or the end of the file, ends it too:
  // the ';' is missing (mazda_2017.dbc's last VAL_ lines); at_statement_end() is then true.
  bool at_statement_end() const;
  // Consumes the ';'; if it is missing as above, records a warning and returns; anything else
  // is an error "expected ';' after <what>".
  void end_statement(const std::string& what, std::vector<std::string>& warnings);
  // Skips a statement the reader does not interpret, strings included, to its end.
  void skip_statement(std::vector<std::string>& warnings);

  // Throws "FILE:LINE: what (near 'token')" at the next token, or at `token`.
  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void fail_at(const DbcToken& token, const std::string& what) const;

 private:
  bool keyword_starts_line() const;

  std::string file_;
  // Lexing on demand changes only what is buffered, not what the parser sees: peek stays const.
  mutable DbcLexer lexer_;
  mutable std::deque<DbcToken> ahead_;  // tokens lexed but not yet read, the next first
  int previous_line_ = 0;               // of the token next() returned last
};

}  // namespace flipnet::tools

#include "tools/dbc/dbc_cursor.h"

#include <utility>

#include "tools/dbc/dbc_error.h"
#include "tools/dbc/dbc_lexer.h"
#include "tools/dbc/dbc_numbers.h"

namespace flipnet::tools {
namespace {

bool is_name(const std::string& word) {
  if (word.empty()) return false;
  for (const char c : word) {
    const bool ok =
        (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

DbcCursor::DbcCursor(std::string_view text, std::string file)
    : file_(std::move(file)), lexer_(text, file_) {}

const DbcToken& DbcCursor::peek(size_t ahead) const {
  // std::deque keeps references to its elements valid while it grows at the back.
  while (ahead_.size() <= ahead) ahead_.push_back(lexer_.next());
  return ahead_[ahead];
}

DbcToken DbcCursor::next() {
  peek();
  DbcToken token = std::move(ahead_.front());
  ahead_.pop_front();
  previous_line_ = token.line;
  return token;
}

bool DbcCursor::peek_punctuation(char c) const {
  const DbcToken& token = peek();
  return token.kind == DbcTokenKind::kPunctuation && token.text[0] == c;
}

bool DbcCursor::accept_punctuation(char c) {
  if (!peek_punctuation(c)) return false;
  next();
  return true;
}

bool DbcCursor::peek_word(const char* word) const {
  return peek().kind == DbcTokenKind::kWord && peek().text == word;
}

bool DbcCursor::accept_word(const char* word) {
  if (!peek_word(word)) return false;
  next();
  return true;
}

void DbcCursor::expect_punctuation(char c, const std::string& what) {
  if (!accept_punctuation(c)) fail("expected " + what);
}

std::string DbcCursor::expect_word(const std::string& what) {
  if (peek().kind != DbcTokenKind::kWord) fail("expected " + what);
  return next().text;
}

std::string DbcCursor::expect_name(const std::string& what) {
  // A keyword opening a line is the next statement, not a name: the name is missing.
  if (peek().kind != DbcTokenKind::kWord || !is_name(peek().text) || keyword_starts_line())
    fail("expected " + what + " (letters, digits, '_')");
  return next().text;
}

std::string DbcCursor::expect_string(const std::string& what) {
  if (peek().kind != DbcTokenKind::kString) fail("expected " + what + " in double quotes");
  return next().text;
}

uint64_t DbcCursor::expect_unsigned(const std::string& what, uint64_t max) {
  const auto value =
      peek().kind == DbcTokenKind::kWord ? parse_dbc_unsigned(peek().text) : std::nullopt;
  if (!value) fail("expected " + what + " (an unsigned integer)");
  if (*value > max) fail(what + " is above " + std::to_string(max));
  next();
  return *value;
}

int64_t DbcCursor::expect_integer(const std::string& what) {
  const auto value =
      peek().kind == DbcTokenKind::kWord ? parse_dbc_integer(peek().text) : std::nullopt;
  if (!value) fail("expected " + what + " (an integer)");
  next();
  return *value;
}

double DbcCursor::expect_number(const std::string& what) {
  const auto value =
      peek().kind == DbcTokenKind::kWord ? parse_dbc_number(peek().text) : std::nullopt;
  if (!value) fail("expected " + what + " (a number)");
  next();
  return *value;
}

bool DbcCursor::keyword_starts_line() const {
  const DbcToken& token = peek();
  return token.kind == DbcTokenKind::kWord && token.starts_line && is_dbc_keyword(token.text);
}

bool DbcCursor::at_statement_end() const {
  return peek_punctuation(';') || at_end() || keyword_starts_line();
}

void DbcCursor::end_statement(const std::string& what, std::vector<std::string>& warnings) {
  if (accept_punctuation(';')) return;
  if (at_end() || keyword_starts_line()) {
    // The line of the statement that lacks it: the token before this one.
    const int line = previous_line_ > 0 ? previous_line_ : peek().line;
    warnings.push_back(dbc_message(file_, line, "missing ';' after " + what));
    return;
  }
  fail("expected ';' after " + what);
}

void DbcCursor::skip_statement(std::vector<std::string>& warnings) {
  const DbcToken keyword = next();
  while (!at_statement_end()) next();
  end_statement(keyword.text + " statement", warnings);
}

void DbcCursor::fail(const std::string& what) const {
  fail_at(peek(), what);
}

void DbcCursor::fail_at(const DbcToken& token, const std::string& what) const {
  const std::string near = token.kind == DbcTokenKind::kEnd      ? "end of file"
                           : token.kind == DbcTokenKind::kString ? "\"" + token.text + "\""
                                                                 : token.text;
  throw_dbc_error(file_, token.line, what, near);
}

}  // namespace flipnet::tools

#include "tools/dbc/dbc_lexer.h"

#include <cstring>

#include "tools/dbc/dbc_error.h"
#include "tools/dbc/dbc_text.h"

namespace flipnet::tools {
namespace {

bool is_word_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '+' || c == '-';
}

bool is_punctuation(char c) {
  return c != '\0' && std::strchr(":;|@()[],", c) != nullptr;
}

class Lexer {
 public:
  Lexer(const std::string& text, const std::string& file) : text_(text), file_(file) {
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;  // the BOM some Windows tools write
  }

  std::vector<DbcToken> run() {
    std::vector<DbcToken> tokens;
    tokens.reserve(text_.size() / 6);  // production files: one token per 6-8 bytes
    while (skip_space_and_comments()) {
      DbcToken token;
      token.line = line_;
      token.starts_line = line_ != last_token_line_;
      last_token_line_ = line_;
      const char c = text_[pos_];
      if (c == '"') {
        token.kind = DbcTokenKind::kString;
        token.text = read_string();
      } else if (is_word_char(c)) {
        token.kind = DbcTokenKind::kWord;
        const size_t start = pos_;
        while (pos_ < text_.size() && is_word_char(text_[pos_])) ++pos_;
        token.text = text_.substr(start, pos_ - start);
      } else if (is_punctuation(c)) {
        token.kind = DbcTokenKind::kPunctuation;
        token.text = std::string(1, c);
        ++pos_;
      } else {
        throw_dbc_error(file_, line_, "unexpected character outside a string",
                        text_.substr(pos_, 20));
      }
      tokens.push_back(std::move(token));
    }
    DbcToken end;
    end.line = line_;
    end.starts_line = true;
    tokens.push_back(end);
    return tokens;
  }

 private:
  // At a line break (CR LF, LF or CR) consumes it, counts the line and returns true.
  bool take_line_break() {
    if (text_[pos_] == '\r') {
      ++pos_;
      if (pos_ < text_.size() && text_[pos_] == '\n') ++pos_;
    } else if (text_[pos_] == '\n') {
      ++pos_;
    } else {
      return false;
    }
    ++line_;
    return true;
  }

  // False at the end of the text.
  bool skip_space_and_comments() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (take_line_break()) continue;
      if (c == ' ' || c == '\t' || c == '\f' || c == '\v') {
        ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
        while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
      } else {
        return true;
      }
    }
    return false;
  }

  std::string read_string() {
    const int start_line = line_;
    const size_t start = pos_;
    ++pos_;  // the opening quote
    std::string bytes;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '"') {
        ++pos_;
        return dbc_text_to_utf8(bytes);
      }
      if (c == '\\' && pos_ + 1 < text_.size() &&
          (text_[pos_ + 1] == '"' || text_[pos_ + 1] == '\\')) {
        bytes += text_[pos_ + 1];
        pos_ += 2;
      } else if (take_line_break()) {
        bytes += '\n';  // multi-line comments keep their breaks, as LF whatever the file used
      } else {
        bytes += c;
        ++pos_;
      }
    }
    throw_dbc_error(file_, start_line, "string is not closed by '\"' before the end of the file",
                    text_.substr(start, 40));
  }

  const std::string& text_;
  const std::string& file_;
  size_t pos_ = 0;
  int line_ = 1;
  int last_token_line_ = 0;
};

}  // namespace

std::vector<DbcToken> tokenize_dbc(const std::string& text, const std::string& file) {
  return Lexer(text, file).run();
}

}  // namespace flipnet::tools

#include "tools/dbc/dbc_lexer.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <iterator>

#include "tools/common/printable_text.h"
#include "tools/dbc/dbc_error.h"

namespace flipnet::tools {
namespace {

// Text inside DBC strings (comments, units, value names) arrives in whatever code page the tool
// that wrote the file used: UTF-8 from newer tools, Windows-1252/Latin-1 from CANdb++; the model
// holds UTF-8 only. Valid UTF-8 is kept as it is; anything else is read as Latin-1 (each byte one
// code point), so "\xFC" becomes "ü" and no byte is lost. Decided per string: files mix both.
std::string dbc_text_to_utf8(const std::string& bytes) {
  if (is_valid_utf8(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size())) return bytes;
  std::string utf8;
  utf8.reserve(bytes.size() + bytes.size() / 4);
  for (const char c : bytes) {
    const auto byte = static_cast<uint8_t>(c);
    if (byte < 0x80) {
      utf8 += c;
    } else {  // U+0080..U+00FF: two bytes, 110000xx 10xxxxxx
      utf8 += static_cast<char>(0xC0 | (byte >> 6));
      utf8 += static_cast<char>(0x80 | (byte & 0x3F));
    }
  }
  return utf8;
}

bool is_word_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '+' || c == '-';
}

bool is_punctuation(char c) {
  return c != '\0' && std::strchr(":;|@()[],", c) != nullptr;
}

// The longest line of the production files under tests/fixtures/third_party/dbc is 1,840 bytes
// (vw_mqb.dbc's longest VAL_); generators write a whole value table or node list on one line,
// so 1 MiB admits tables of tens of thousands of entries and still refuses a file that is one
// endless line before any of it is read.
constexpr size_t kMaxDbcLineBytes = size_t{1} << 20;

// The line breaks as the lexer counts them (CR LF, LF or a lone CR), checked in one pass.
void check_line_lengths(std::string_view text, const std::string& file) {
  size_t line_start = 0;
  int line = 1;
  for (size_t i = 0; i <= text.size(); ++i) {
    const bool end = i == text.size();
    if (!end && text[i] != '\n' && text[i] != '\r') continue;
    if (i - line_start > kMaxDbcLineBytes)
      throw_dbc_error(file, line,
                      "line length: " + std::to_string(i - line_start) + " bytes; the limit is " +
                          std::to_string(kMaxDbcLineBytes) + " bytes");
    if (end) break;
    if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
    ++line;
    line_start = i + 1;
  }
}

}  // namespace

bool is_dbc_keyword(const std::string& word) {
  // Vector's DBC grammar (the NS_ list CANdb++ writes, plus the statements themselves).
  static const char* const kKeywords[] = {
      "BA_",
      "BA_DEF_",
      "BA_DEF_DEF_",
      "BA_DEF_DEF_REL_",
      "BA_DEF_REL_",
      "BA_DEF_SGTYPE_",
      "BA_REL_",
      "BA_SGTYPE_",
      "BO_",
      "BO_TX_BU_",
      "BS_",
      "BU_",
      "BU_BO_REL_",
      "BU_EV_REL_",
      "BU_SG_REL_",
      "CAT_",
      "CAT_DEF_",
      "CM_",
      "ENVVAR_DATA_",
      "EV_",
      "EV_DATA_",
      "FILTER",
      "NS_",
      "NS_DESC_",
      "SGTYPE_",
      "SGTYPE_VAL_",
      "SG_",
      "SG_MUL_VAL_",
      "SIGTYPE_VALTYPE_",
      "SIG_GROUP_",
      "SIG_TYPE_REF_",
      "SIG_VALTYPE_",
      "VAL_",
      "VAL_TABLE_",
      "VERSION",
  };
  return std::any_of(std::begin(kKeywords), std::end(kKeywords),
                     [&word](const char* keyword) { return word == keyword; });
}

DbcLexer::DbcLexer(std::string_view text, const std::string& file) : text_(text), file_(file) {
  check_line_lengths(text_, file_);
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // the BOM some Windows tools write
}

DbcToken DbcLexer::next() {
  DbcToken token;
  if (!skip_space_and_comments()) {
    token.line = line_;
    token.starts_line = true;
    return token;  // kEnd
  }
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
    token.text = std::string(text_.substr(start, pos_ - start));
  } else if (is_punctuation(c)) {
    token.kind = DbcTokenKind::kPunctuation;
    token.text = std::string(1, c);
    ++pos_;
  } else {
    throw_dbc_error(file_, line_, "unexpected character outside a string",
                    std::string(text_.substr(pos_, 20)));
  }
  return token;
}

// At a line break (CR LF, LF or CR) consumes it, counts the line and returns true.
bool DbcLexer::take_line_break() {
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
bool DbcLexer::skip_space_and_comments() {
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

std::string DbcLexer::read_string() {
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
                  std::string(text_.substr(start, 40)));
}

}  // namespace flipnet::tools

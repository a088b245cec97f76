#include "tools/common/observation_csv.h"

#include "tools/common/observation_number.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

// What a line's fields say it is, before the stream knows whether it has a header row.
enum class FirstLine { kData, kHeader, kMixed, kDefaultNames };

bool is_number(const std::string& field) {
  return number_syntax(field) != NumberSyntax::kNone;
}

// "0", "1", ... "k-1": what to_csv writes as the names of a DataFrame's unnamed columns.
bool are_default_names(const std::vector<std::string>& fields, size_t from) {
  for (size_t i = from; i < fields.size(); ++i) {
    if (fields[i] != std::to_string(i - from)) return false;
  }
  return fields.size() > from;
}

// Empty fields count neither way: an empty name is refused by the header check, an empty value
// by the row's.
FirstLine classify(const std::vector<std::string>& fields, Delimiter delimiter) {
  const bool empty_first = fields[0].empty();
  const size_t from = empty_first ? 1 : 0;
  if (are_default_names(fields, from))
    return empty_first && delimiter == Delimiter::kComma ? FirstLine::kHeader
                                                         : FirstLine::kDefaultNames;
  size_t names = 0, numbers = 0;
  for (size_t i = from; i < fields.size(); ++i) {
    if (fields[i].empty()) continue;
    ++(is_number(fields[i]) ? numbers : names);
  }
  if (names == 0) return FirstLine::kData;
  return numbers == 0 ? FirstLine::kHeader : FirstLine::kMixed;
}

// A comment's first word, up to a blank or punctuation.
std::string first_word(const std::string& comment) {
  const std::string text = trim_blanks(comment.substr(1));
  return text.substr(0, text.find_first_of(" \t.,:;!?()"));
}

std::string lower(std::string text) {
  for (char& c : text) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return text;
}

std::string columns(size_t count) {
  return std::to_string(count) + (count == 1 ? " column" : " columns");
}

}  // namespace

ObservationCsv::ObservationCsv(std::istream& in, std::string name, size_t width,
                               ObservationCsvOptions options)
    : in_(in), name_(std::move(name)), width_(width), options_(options) {}

std::string ObservationCsv::here() const {
  return name_ + ":" + std::to_string(line_);
}

bool ObservationCsv::read_line() {
  // std::getline would buffer a line of any length: this stops at the limit.
  text_.clear();
  const std::istream::sentry sentry(in_, true);
  if (!sentry) return false;
  std::streambuf& buffer = *in_.rdbuf();
  constexpr auto kEnd = std::char_traits<char>::eof();
  auto c = buffer.sbumpc();
  if (c == kEnd) {
    in_.setstate(std::ios::eofbit | std::ios::failbit);
    return false;
  }
  ++line_;
  for (; c != kEnd && c != '\n'; c = buffer.sbumpc()) {
    if (text_.size() == kMaxObservationLineBytes)
      throw ToolError(here() + ": line length: more than " +
                      std::to_string(kMaxObservationLineBytes) + " bytes; the limit is " +
                      std::to_string(kMaxObservationLineBytes));
    text_.push_back(std::char_traits<char>::to_char_type(c));
  }
  if (c == kEnd) in_.setstate(std::ios::eofbit);
  if (line_ == 1 && text_.compare(0, 3, "\xEF\xBB\xBF") == 0) text_.erase(0, 3);
  if (!text_.empty() && text_.back() == '\r') text_.pop_back();
  if (text_.find('\r') != std::string::npos)
    throw ToolError(here() + ": a carriage return inside the line; lines end with LF or CRLF");
  return true;
}

bool ObservationCsv::is_reset_marker(const std::string& comment) const {
  if (trim_blanks(comment.substr(1)) == "reset") return true;
  if (lower(first_word(comment)) == "reset")
    throw ToolError(here() + ": '" + shown(comment) +
                    "' is not the reset marker: write '# reset' alone on its line to reset the "
                    "policy there, or reword the comment");
  return false;
}

void ObservationCsv::check_line(const std::string& content) const {
  const size_t field_count = count_fields(content, delimiter_);
  if (field_count > kMaxObservationFields)
    throw ToolError(here() + ": field count: " + std::to_string(field_count) + "; the limit is " +
                    std::to_string(kMaxObservationFields) +
                    " (the runtime's widest observation and an index column)");
  if (content.find('"') != std::string::npos)
    throw ToolError(here() +
                    ": a '\"': quoted fields are not read; name the columns without ',' or '\"', "
                    "so that pandas writes no quotes");
  if (first_line_ != 0 && delimiter_ == Delimiter::kBlanks &&
      content.find(',') != std::string::npos)
    throw ToolError(here() + ": a ',' in a file delimited by spaces and tabs (line " +
                    std::to_string(first_line_) + " has no ','); use one delimiter throughout");
  const std::vector<std::string> fields = split_fields(content, delimiter_, false);
  for (size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].find(';') != std::string::npos)
      throw ToolError(here() + ": field " + std::to_string(i + 1) + ": '" + shown(fields[i]) +
                      "': ';' is not a delimiter; separate values by ',' or by spaces and tabs");
  }
}

bool ObservationCsv::next(std::vector<float>& values) {
  resets_ = 0;
  while (read_line()) {
    const std::string content = trim_blanks(text_);
    if (content.empty()) continue;
    if (content[0] == '#') {
      if (is_reset_marker(content)) {
        ++resets_;
        after_marker_ = true;
      }
      continue;
    }
    if (first_line_ == 0)
      delimiter_ = content.find(',') != std::string::npos ? Delimiter::kComma : Delimiter::kBlanks;
    check_line(content);
    const bool follows_marker = after_marker_;
    after_marker_ = false;
    if (first_line_ == 0 ? take_first_line(content) : skip_header_again(follows_marker)) continue;
    read_row(content, values);
    return true;
  }
  if (in_.bad()) throw ToolError(name_ + ": read error after line " + std::to_string(line_));
  return false;
}

// Decides the layout; true when the line is the header row.
bool ObservationCsv::take_first_line(const std::string& content) {
  using Header = ObservationCsvOptions::Header;
  first_line_ = line_;
  index_ = options_.index_column;
  // Blank-delimited, a header's leading blank is pandas' empty index name: the raw line keeps it.
  const std::vector<std::string> fields = split_fields(text_, delimiter_, true);
  const FirstLine kind = classify(fields, delimiter_);
  if (options_.header == Header::kPresent ||
      (options_.header == Header::kDetect && kind == FirstLine::kHeader)) {
    take_header(fields);
    return true;
  }
  if (options_.header == Header::kDetect && kind == FirstLine::kDefaultNames)
    throw ToolError(here() + ": '" + shown(content) +
                    "' reads both as a data row and as pandas' default column names (to_csv of a "
                    "DataFrame without column names); pass --header to read it as a header row, "
                    "--no-header to read it as data");
  first_line_mixed_ = options_.header == Header::kDetect && kind == FirstLine::kMixed;
  return false;
}

void ObservationCsv::take_header(const std::vector<std::string>& fields) {
  header_line_ = line_;
  header_ = fields;
  index_ = index_ || fields[0].empty();
  const size_t first_name = index_ ? 1 : 0;
  for (size_t i = first_name; i < fields.size(); ++i) {
    if (fields[i].empty())
      throw ToolError(here() + ": header field " + std::to_string(i + 1) +
                      " is empty; every column after the index needs a name");
  }
  const std::vector<std::string> names(fields.begin() + static_cast<std::ptrdiff_t>(first_name),
                                       fields.end());
  if (names.size() == width_) return;
  const std::string obs_dim = "; the model's obs_dim is " + std::to_string(width_);
  if (index_)
    throw ToolError(here() + ": the header row names " + columns(names.size()) +
                    " after the index column (" + listed(names) + ")" + obs_dim);
  std::string hint;
  if (names.size() == width_ + 1)
    hint = "; if the first column ('" + shown(names[0]) +
           "') is an index, as pandas' to_csv writes unless index=False, pass --index-column";
  throw ToolError(here() + ": the header row names " + columns(names.size()) + " (" +
                  listed(names) + ")" + obs_dim + hint);
}

// The header row again: what to_csv writes after "# reset" when it appends an episode.
bool ObservationCsv::skip_header_again(bool follows_marker) const {
  if (header_line_ == 0) return false;
  const std::vector<std::string> fields = split_fields(text_, delimiter_, true);
  const std::string header_line = "line " + std::to_string(header_line_) + "'s header row";
  if (fields == header_) {
    if (follows_marker) return true;
    throw ToolError(here() + ": " + header_line +
                    " again, with no '# reset' line before it; put '# reset' before it to start "
                    "a new episode there, or remove it");
  }
  const FirstLine kind = classify(fields, delimiter_);
  if (follows_marker && (kind == FirstLine::kHeader || kind == FirstLine::kDefaultNames)) {
    std::string first;
    for (const std::string& field : header_) first += (first.empty() ? "" : ",") + field;
    throw ToolError(here() + ": a header row unlike line " + std::to_string(header_line_) +
                    "'s ('" + shown(first) + "'): every episode must have the same columns");
  }
  return false;
}

void ObservationCsv::read_row(const std::string& content, std::vector<float>& values) const {
  const std::vector<std::string> fields = split_fields(content, delimiter_, false);
  values.clear();
  for (size_t i = index_ ? 1 : 0; i < fields.size(); ++i) {
    const std::string& field = fields[i];
    const std::string where = here() + ": field " + std::to_string(i + 1);
    if (field.empty())
      throw ToolError(where + ": empty value (pandas writes NaN as an empty field)");
    if (field.find('#') != std::string::npos)
      throw ToolError(where + ": '" + shown(field) +
                      "': a '#' starts a comment only at the start of a line");
    if (delimiter_ == Delimiter::kComma && field.find_first_of(" \t") != std::string::npos)
      throw ToolError(where + ": '" + shown(field) +
                      "' holds a space or tab, but the file is comma-delimited (line " +
                      std::to_string(first_line_) +
                      " has a ','): values are separated by ',' only");
    try {
      values.push_back(observation_value(field, where));
    } catch (const ToolError& e) {
      if (!first_line_mixed_ || line_ != first_line_) throw;
      throw ToolError(std::string(e.what()) + " (line " + std::to_string(line_) +
                      " holds numbers too, so it is read as data, not as a header row; pass "
                      "--header if it is one)");
    }
  }
  if (values.size() == width_) return;
  const std::string expected = ": expected " + std::to_string(width_) + " values";
  const std::string found = ", found " + std::to_string(values.size());
  if (index_)
    throw ToolError(here() + expected + " after the index column (the model's obs_dim)" + found);
  throw ToolError(here() + expected + " (the model's obs_dim)" + found +
                  (values.size() == width_ + 1
                       ? "; if the first column is an index, pass --index-column"
                       : ""));
}

std::string ObservationCsv::layout() const {
  if (first_line_ == 0) return "";
  std::string out =
      delimiter_ == Delimiter::kComma ? "comma-delimited" : "delimited by spaces and tabs";
  out += header_line_ != 0 ? ", header row at line " + std::to_string(header_line_)
                           : std::string(", no header row");
  if (index_) out += ", index column (not read)";
  return out;
}

}  // namespace flipnet::tools

// Reads an observation stream as docs/replay.md defines it: one control step per line, `width`
// finite numbers, comma- or blank-delimited (the first non-comment line decides), as numpy's
// savetxt and pandas' to_csv write them: '#' comment lines, an optional header row, an optional
// index column, and "# reset" lines that start a new episode. Anything it cannot read without
// guessing stops the stream with an error naming the line and the field.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "tools/common/csv_fields.h"

namespace flipnet::tools {

// The runtime's widest observation is 65,536 values (runtime/model.cc); numpy's %.18e writes 26
// characters a value at most, with its sign, pandas' repr fewer. 64 bytes a value leaves room for
// the delimiter, padding and an index, so every real row fits many times over (a humanoid's 376
// values take 10 KB); a longer line is refused before more of it is read.
inline constexpr size_t kMaxObservationLineBytes = size_t{65536} * 64;  // 4 MiB
// A value for each of the runtime's widest observation, and an index: without it, a line of
// commas within the length limit would make 4 Mi empty fields, 32 bytes each.
inline constexpr size_t kMaxObservationFields = 65536 + 1;

struct ObservationCsvOptions {
  // kDetect: the first non-comment line is a header row when it holds names and no numbers, or
  // an empty first field and then names or 0, 1, ... (pandas' unnamed index and columns).
  enum class Header { kDetect, kPresent, kAbsent };
  Header header = Header::kDetect;
  // The first field of every line is an index (pandas' to_csv default), never read. Without it
  // an index column is recognised only by a header row whose first field is empty.
  bool index_column = false;
};

class ObservationCsv {
 public:
  ObservationCsv(std::istream& in, std::string name, size_t width,
                 ObservationCsvOptions options = {});

  // Next row into `values` (width floats); false at the end. Throws ToolError on a bad line,
  // and on a line beyond kMaxObservationLineBytes or kMaxObservationFields.
  bool next(std::vector<float>& values);
  size_t line_number() const { return line_; }
  // "# reset" lines between the row before and the row next() returned (after it returned
  // false: those after the last row).
  size_t resets_before_row() const { return resets_; }
  // What the first non-comment line decided, e.g. "comma-delimited, header row at line 1, index
  // column (not read)"; "" before it.
  std::string layout() const;

 private:
  bool read_line();
  bool is_reset_marker(const std::string& comment) const;
  void check_line(const std::string& content) const;
  bool take_first_line(const std::string& content);
  void take_header(const std::vector<std::string>& fields);
  bool skip_header_again(bool follows_marker) const;
  void read_row(const std::string& content, std::vector<float>& values) const;
  std::string here() const;

  std::istream& in_;
  std::string name_;
  size_t width_;
  ObservationCsvOptions options_;
  size_t line_ = 0;
  std::string text_;  // the current line without its line end
  size_t resets_ = 0;
  bool after_marker_ = false;
  size_t first_line_ = 0;  // the first non-comment line; 0 before it
  Delimiter delimiter_ = Delimiter::kComma;
  size_t header_line_ = 0;           // 0: no header row
  std::vector<std::string> header_;  // its fields, the index's included
  bool index_ = false;
  bool first_line_mixed_ = false;  // names and numbers on the first line: read as data
};

}  // namespace flipnet::tools

// Reads an observation stream: one control step per line, `width` comma-separated finite
// numbers. Blank lines and lines starting with '#' are skipped. Any other bad line stops the
// stream with an error naming the line and the field.
#pragma once

#include <istream>
#include <string>
#include <vector>

namespace flipnet::tools {

class ObservationCsv {
 public:
  ObservationCsv(std::istream& in, std::string name, size_t width);

  // Next row into `values` (width floats); false at the end. Throws ToolError on a bad row.
  bool next(std::vector<float>& values);
  size_t line_number() const { return line_; }

 private:
  std::istream& in_;
  std::string name_;
  size_t width_;
  size_t line_ = 0;
  std::string text_;
};

}  // namespace flipnet::tools

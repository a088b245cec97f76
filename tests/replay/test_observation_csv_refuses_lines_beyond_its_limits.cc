// The observation reader's bounds (tools/common/observation_csv.h): a line is read up to
// kMaxObservationLineBytes and refused past it before more is buffered; a line of more than
// kMaxObservationFields fields is refused before it is split; a message lists 16 names at most.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "tools/common/observation_csv.h"
#include "tools/common/tool_error.h"

using flipnet::tools::kMaxObservationFields;
using flipnet::tools::kMaxObservationLineBytes;
using flipnet::tools::ObservationCsv;

namespace {

size_t count_rows(const std::string& text, size_t width) {
  std::istringstream in(text);
  ObservationCsv csv(in, "obs.csv", width);
  std::vector<float> row;
  size_t rows = 0;
  while (csv.next(row)) ++rows;
  return rows;
}

}  // namespace

TEST_CASE("an observation line of the length limit is read, one byte more is refused", "[replay]") {
  // One value written with leading zeros: a valid row of exactly the limit.
  std::string line(kMaxObservationLineBytes, '0');
  line.back() = '1';
  CHECK(count_rows(line + "\n2\n", 1) == 2);
  CHECK(count_rows("2\r\n" + line, 1) == 2);  // the last line needs no line end
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(count_rows("2\n0" + line + "\n", 1),
                    Contains("obs.csv:2: line length: more than 4194304 bytes; the limit is "
                             "4194304"));
}

TEST_CASE("the line length limit admits the runtime's widest observation in numpy's longest format",
          "[replay]") {
  // 65,536 values as numpy's savetxt(fmt='%.18e') writes them, negative: 26 characters each.
  std::string line;
  for (size_t i = 0; i < 65536; ++i)
    line += (i ? "," : "") + std::string("-1.234567890123456789e+30");
  REQUIRE(line.size() < kMaxObservationLineBytes / 2);
  CHECK(count_rows(line + "\n", 65536) == 1);
}

TEST_CASE("an observation line of more fields than the limit is refused by its count", "[replay]") {
  using Catch::Matchers::Contains;
  std::string commas(kMaxObservationFields - 1, ',');  // the limit: one field per comma, and one
  CHECK_THROWS_WITH(count_rows("1" + commas + "\n", 2),
                    Contains("obs.csv:1: field 2: empty value"));
  CHECK_THROWS_WITH(count_rows("1," + commas + "\n", 2),
                    Contains("obs.csv:1: field count: 65538; the limit is 65537"));
  std::string blanks;
  for (size_t i = 0; i <= kMaxObservationFields; ++i) blanks += "1 ";
  CHECK_THROWS_WITH(count_rows(blanks + "\n", 2),
                    Contains("obs.csv:1: field count: 65538; the limit is 65537"));
}

TEST_CASE("a header of many names is refused with the first 16 listed and the rest counted",
          "[replay]") {
  std::string header = "name0";
  for (int i = 1; i < 1000; ++i) header += ",name" + std::to_string(i);
  try {
    count_rows(header + "\n1,2\n", 2);
    FAIL("a header of 1000 names was taken for obs_dim 2");
  } catch (const flipnet::tools::ToolError& e) {
    const std::string message = e.what();
    CHECK_THAT(message, Catch::Matchers::Contains("names 1000 columns (name0, name1,"));
    CHECK_THAT(message, Catch::Matchers::Contains("name15, ... (984 more))"));
    CHECK(message.size() < 400);
  }
}

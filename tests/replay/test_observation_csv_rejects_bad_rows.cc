#include <catch2/catch.hpp>

#include <sstream>

#include "tools/common/observation_csv.h"
#include "tools/common/tool_error.h"

using flipnet::tools::ObservationCsv;
using flipnet::tools::ToolError;

namespace {
std::vector<std::vector<float>> read_all(const std::string& text, size_t width) {
  std::istringstream in(text);
  ObservationCsv csv(in, "obs.csv", width);
  std::vector<std::vector<float>> rows;
  std::vector<float> row;
  while (csv.next(row)) rows.push_back(row);
  return rows;
}
}  // namespace

TEST_CASE("observation CSV reads rows, skipping blank and comment lines", "[replay]") {
  const auto rows = read_all("# p, v\n1.5, -2\n\n  3e-1 ,4\r\n", 2);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0][0] == 1.5f);
  CHECK(rows[0][1] == -2.0f);
  CHECK(rows[1][0] == 0.3f);
  CHECK(rows[1][1] == 4.0f);
}

TEST_CASE("observation CSV names the line and field of every bad row", "[replay]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(read_all("1,2\n1,2,3\n", 2), Contains("obs.csv:2") && Contains("expected 2"));
  CHECK_THROWS_WITH(read_all("1,2\n1\n", 2), Contains("obs.csv:2") && Contains("found 1"));
  CHECK_THROWS_WITH(read_all("1,abc\n", 2),
                    Contains("obs.csv:1: field 2") && Contains("not a number"));
  CHECK_THROWS_WITH(read_all("nan,1\n", 2), Contains("field 1") && Contains("NaN or infinite"));
  CHECK_THROWS_WITH(read_all("1,inf\n", 2), Contains("NaN or infinite"));
  CHECK_THROWS_WITH(read_all("1,,2\n", 3), Contains("field 2: empty value"));
  CHECK_THROWS_WITH(read_all("1,1e39\n", 2), Contains("overflows float32"));
  CHECK_THROWS_WITH(read_all("1,2x\n", 2), Contains("not a number: '2x'"));
  CHECK_THROWS_AS(read_all("1,2,\n", 2), ToolError);
}

namespace {
std::vector<std::vector<float>> read_with(const std::string& text, size_t width,
                                          flipnet::tools::ObservationCsvOptions options) {
  std::istringstream in(text);
  ObservationCsv csv(in, "obs.csv", width, options);
  std::vector<std::vector<float>> rows;
  std::vector<float> row;
  while (csv.next(row)) rows.push_back(row);
  return rows;
}
}  // namespace

TEST_CASE("observation CSV keeps to the delimiter of its first line and says which it is",
          "[replay]") {
  using Catch::Matchers::Contains;
  CHECK(read_all("1 2\n\t3\t 4 \n", 2) == std::vector<std::vector<float>>{{1, 2}, {3, 4}});
  CHECK_THROWS_WITH(read_all("1 2\n3,4\n", 2),
                    Contains("obs.csv:2: a ',' in a file delimited by spaces and tabs (line 1 has "
                             "no ','); use one delimiter throughout"));
  CHECK_THROWS_WITH(read_all("1,2\n3 4,5\n", 2),
                    Contains("obs.csv:2: field 1: '3 4' holds a space or tab, but the file is "
                             "comma-delimited (line 1 has a ','): values are separated by ',' "
                             "only"));
  CHECK_THROWS_WITH(read_all("1;2\n", 2),
                    Contains("obs.csv:1: field 1: '1;2': ';' is not a delimiter; separate "
                             "values by ',' or by spaces and tabs"));
  CHECK_THROWS_WITH(read_all("1,2 # note\n", 2),
                    Contains("obs.csv:1: field 2: '2 # note': a '#' starts a comment only at "
                             "the start of a line"));
}

TEST_CASE("observation CSV reads decimal numbers only, with a sign, a point and an exponent",
          "[replay]") {
  using Catch::Matchers::Contains;
  CHECK(read_all("+1.5,-.5\n5.,1E+2\n007,-0e-0\n", 2) ==
        std::vector<std::vector<float>>{{1.5f, -0.5f}, {5.0f, 100.0f}, {7.0f, -0.0f}});
  CHECK_THROWS_WITH(read_all("0x10,1\n", 2), Contains("field 1: not a number: '0x10'"));
  CHECK_THROWS_WITH(read_all("1,+-2\n", 2), Contains("field 2: not a number: '+-2'"));
  CHECK_THROWS_WITH(read_all("1,1e\n", 2), Contains("field 2: not a number: '1e'"));
  CHECK_THROWS_WITH(read_all("1,.\n", 2), Contains("field 2: not a number: '.'"));
  CHECK_THROWS_WITH(read_all("1,-Infinity\n", 2), Contains("field 2: value is NaN or infinite"));
  CHECK_THROWS_WITH(read_all("NAN,1\n", 2), Contains("field 1: value is NaN or infinite"));
  CHECK_THROWS_WITH(read_all("1,1e400\n", 2), Contains("field 2: value out of range: '1e400'"));
  CHECK_THROWS_WITH(read_all("1,\x01\x1b[2J\n", 2),
                    Contains("field 2: not a number: '\\x01\\x1B[2J'"));  // no terminal escapes
}

TEST_CASE("observation CSV takes LF and CRLF line ends and a UTF-8 byte order mark", "[replay]") {
  using Catch::Matchers::Contains;
  CHECK(read_all("\xEF\xBB\xBFp,v\r\n1,2\r\n", 2) == std::vector<std::vector<float>>{{1, 2}});
  CHECK_THROWS_WITH(read_all("1,2\r3,4\n", 2),
                    Contains("obs.csv:1: a carriage return inside the line; lines end with LF "
                             "or CRLF"));
}

TEST_CASE("observation CSV checks a header row's names against obs_dim", "[replay]") {
  using Catch::Matchers::Contains;
  CHECK(read_all("p,v\n1,2\n", 2).size() == 1);
  CHECK(read_all("# recorded\n\n  p v\n0 1 2\n", 2) == std::vector<std::vector<float>>{{1, 2}});
  CHECK_THROWS_WITH(read_all("p,v,a\n1,2,3\n", 2),
                    Contains("obs.csv:1: the header row names 3 columns (p, v, a); the model's "
                             "obs_dim is 2"));
  CHECK_THROWS_WITH(read_all(",p\n0,1\n", 2),
                    Contains("obs.csv:1: the header row names 1 column after the index column "
                             "(p); the model's obs_dim is 2"));
  CHECK_THROWS_WITH(read_all("p,,v\n1,2,3\n", 3),
                    Contains("obs.csv:1: header field 2 is empty; every column after the index "
                             "needs a name"));
  CHECK_THROWS_WITH(read_all("t,0.5\n1,2\n", 2),
                    Contains("obs.csv:1: field 1: not a number: 't' (line 1 holds numbers too, "
                             "so it is read as data, not as a header row; pass --header if it is "
                             "one)"));
  CHECK_THROWS_WITH(read_all("1,\"a,b\"\n", 2),
                    Contains("obs.csv:1: a '\"': quoted fields are not read; name the columns "
                             "without ',' or '\"', so that pandas writes no quotes"));
  CHECK_THROWS_WITH(read_all("p,v\n1,2\np,v\n3,4\n", 2),
                    Contains("obs.csv:3: line 1's header row again, with no '# reset' line "
                             "before it; put '# reset' before it to start a new episode there, "
                             "or remove it"));
  CHECK_THROWS_WITH(read_all("p,v\n1,2\n# reset\nq,v\n3,4\n", 2),
                    Contains("obs.csv:4: a header row unlike line 1's ('p,v'): every episode "
                             "must have the same columns"));
}

TEST_CASE("observation CSV --header and --no-header decide the first line", "[replay]") {
  using Catch::Matchers::Contains;
  using Header = flipnet::tools::ObservationCsvOptions::Header;
  flipnet::tools::ObservationCsvOptions options;
  options.header = Header::kPresent;
  CHECK(read_with("t,0.5\n1,2\n", 2, options) == std::vector<std::vector<float>>{{1, 2}});
  CHECK(read_with("5,6\n1,2\n", 2, options) == std::vector<std::vector<float>>{{1, 2}});
  options.header = Header::kAbsent;
  CHECK_THROWS_WITH(read_with("p,v\n1,2\n", 2, options),
                    Contains("obs.csv:1: field 1: not a number: 'p'"));
  CHECK_THROWS_WITH(read_with(",p,v\n0,1,2\n", 2, options),
                    Contains("obs.csv:1: field 1: empty value"));
}

TEST_CASE("observation CSV counts the values after an index column", "[replay]") {
  using Catch::Matchers::Contains;
  flipnet::tools::ObservationCsvOptions options;
  options.index_column = true;
  CHECK(read_with("a,1,2\n,3,4\n2024-01-01T00:00,5,6\n", 2, options) ==
        std::vector<std::vector<float>>{{1, 2}, {3, 4}, {5, 6}});
  CHECK_THROWS_WITH(read_with("5,1\n", 2, options),
                    Contains("obs.csv:1: expected 2 values after the index column (the model's "
                             "obs_dim), found 1"));
  CHECK_THROWS_WITH(read_with("step,p\n0,1\n", 2, options),
                    Contains("obs.csv:1: the header row names 1 column after the index column "
                             "(p); the model's obs_dim is 2"));
  // Without the flag, one value too many hints at an index column.
  CHECK_THROWS_WITH(read_all("5,1,2\n", 2),
                    Contains("obs.csv:1: expected 2 values (the model's obs_dim), found 3; if "
                             "the first column is an index, pass --index-column"));
}

#include <catch2/catch.hpp>

#include <sstream>

#include "tools/common/tool_error.h"
#include "tools/replay/observation_csv.h"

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

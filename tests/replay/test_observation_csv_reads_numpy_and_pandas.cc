// The committed files of tests/replay/fixtures/, written by numpy's savetxt and pandas' to_csv
// (tests/replay/make_csv_fixtures.py), read to exactly the float32 rows of the file they were made
// from; the layouts that are ambiguous are refused until a flag says what they are.
#include <catch2/catch.hpp>

#include <fstream>
#include <string>
#include <vector>

#include "tools/common/observation_csv.h"

namespace flipnet::tools {
namespace {

using Catch::Matchers::Contains;
using Header = ObservationCsvOptions::Header;
using Rows = std::vector<std::vector<float>>;

constexpr size_t kRows = 40;

struct Read {
  Rows rows;
  std::vector<size_t> resets;  // resets_before_row() of each row
  std::string layout;
};

Read read_file(const std::string& path, ObservationCsvOptions options = {}) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in);
  ObservationCsv csv(in, path, 2, options);
  Read read;
  std::vector<float> row;
  while (csv.next(row)) {
    read.rows.push_back(row);
    read.resets.push_back(csv.resets_before_row());
  }
  read.layout = csv.layout();
  return read;
}

std::string fixture(const std::string& name) {
  return std::string(FLIPNET_SOURCE_DIR) + "/tests/replay/fixtures/" + name;
}

// The first 40 rows of the file the fixtures were made from, read as they always were.
Rows source_rows() {
  Rows rows = read_file(std::string(FLIPNET_SOURCE_DIR) +
                        "/models/double-integrator/flipnet-observations.csv")
                  .rows;
  REQUIRE(rows.size() > kRows);
  rows.resize(kRows);
  return rows;
}

void check_same_rows(const Read& read) {
  const Rows expected = source_rows();
  REQUIRE(read.rows.size() == expected.size());
  for (size_t r = 0; r < expected.size(); ++r) {
    INFO("row " << r);
    CHECK(read.rows[r] == expected[r]);  // bit for bit: every format carries a float32 exactly
  }
}

TEST_CASE("observation CSV reads numpy savetxt's default, comma, header and tab/CRLF output",
          "[replay]") {
  const Read plain = read_file(fixture("numpy_default.txt"));
  check_same_rows(plain);
  CHECK(plain.layout == "delimited by spaces and tabs, no header row");
  const Read comma = read_file(fixture("numpy_comma.csv"));
  check_same_rows(comma);
  CHECK(comma.layout == "comma-delimited, no header row");
  check_same_rows(read_file(fixture("numpy_comma_header.csv")));  // '# ' header: a comment
  check_same_rows(read_file(fixture("numpy_tab_crlf.tsv")));
}

TEST_CASE("observation CSV reads pandas to_csv output with and without its index column",
          "[replay]") {
  const Read indexed = read_file(fixture("pandas_index.csv"));
  check_same_rows(indexed);
  CHECK(indexed.layout == "comma-delimited, header row at line 1, index column (not read)");
  const Read plain = read_file(fixture("pandas_no_index.csv"));
  check_same_rows(plain);
  CHECK(plain.layout == "comma-delimited, header row at line 1");
  // Unnamed columns are named 0, 1: after pandas' empty index name that is still a header.
  check_same_rows(read_file(fixture("pandas_default_names.csv")));
  // sep=' ': the empty index name is the line's leading space.
  const Read spaced = read_file(fixture("pandas_space_index.txt"));
  check_same_rows(spaced);
  CHECK(spaced.layout ==
        "delimited by spaces and tabs, header row at line 1, index column (not read)");
}

TEST_CASE("observation CSV refuses a named index column until --index-column says it is one",
          "[replay]") {
  CHECK_THROWS_WITH(read_file(fixture("pandas_named_index.csv")),
                    Contains("pandas_named_index.csv:1: the header row names 3 columns (step, "
                             "position_m, velocity_m_per_s); the model's obs_dim is 2") &&
                        Contains("if the first column ('step') is an index") &&
                        Contains("pass --index-column"));
  ObservationCsvOptions options;
  options.index_column = true;
  check_same_rows(read_file(fixture("pandas_named_index.csv"), options));
  check_same_rows(read_file(fixture("pandas_index.csv"), options));
}

TEST_CASE("observation CSV refuses pandas' default names 0,1 without an index: header or data?",
          "[replay]") {
  CHECK_THROWS_WITH(read_file(fixture("pandas_default_names_no_index.csv")),
                    Contains("pandas_default_names_no_index.csv:1: '0,1' reads both as a data "
                             "row and as pandas' default column names") &&
                        Contains("pass --header to read it as a header row, --no-header to read "
                                 "it as data"));
  ObservationCsvOptions options;
  options.header = Header::kPresent;
  check_same_rows(read_file(fixture("pandas_default_names_no_index.csv"), options));
  options.header = Header::kAbsent;
  const Read as_data = read_file(fixture("pandas_default_names_no_index.csv"), options);
  REQUIRE(as_data.rows.size() == kRows + 1);
  CHECK(as_data.rows[0] == std::vector<float>{0.0f, 1.0f});
}

TEST_CASE("observation CSV names pandas' empty NaN field by line and field", "[replay]") {
  CHECK_THROWS_WITH(read_file(fixture("pandas_nan.csv")),
                    Contains("pandas_nan.csv:5: field 3: empty value (pandas writes NaN as an "
                             "empty field)"));
}

TEST_CASE("observation CSV marks the rows after each '# reset' line of numpy and pandas files",
          "[replay]") {
  std::vector<size_t> numpy_resets(kRows, 0), pandas_resets(kRows, 0);
  numpy_resets[0] = 1;  // savetxt's header="reset" comes before the first episode too
  numpy_resets[kRows / 2] = 1;
  pandas_resets[kRows / 2] = 1;
  const Read numpy = read_file(fixture("numpy_episodes.csv"));
  check_same_rows(numpy);
  CHECK(numpy.resets == numpy_resets);
  const Read pandas = read_file(fixture("pandas_episodes.csv"));  // its header again after it
  check_same_rows(pandas);
  CHECK(pandas.resets == pandas_resets);
}

}  // namespace
}  // namespace flipnet::tools

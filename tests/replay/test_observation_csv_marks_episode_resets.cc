// The episode-reset marker: a comment line that is exactly "# reset" (spaces aside). The reader
// counts the markers before each row, so the caller resets the policy exactly there; a comment
// that starts with the word "reset" but is not the marker is refused rather than skipped.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "tools/common/observation_csv.h"

namespace flipnet::tools {
namespace {

using Catch::Matchers::Contains;

struct Read {
  std::vector<float> first_values;  // column 0 of each row
  std::vector<size_t> resets;       // resets_before_row() of each row
  size_t trailing_resets = 0;       // resets_before_row() after next() returned false
};

Read read_all(const std::string& text) {
  std::istringstream in(text);
  ObservationCsv csv(in, "obs.csv", 1);
  Read read;
  std::vector<float> row;
  while (csv.next(row)) {
    read.first_values.push_back(row[0]);
    read.resets.push_back(csv.resets_before_row());
  }
  read.trailing_resets = csv.resets_before_row();
  return read;
}

TEST_CASE("reset marker: counted before the row that follows it, anywhere in the stream",
          "[replay]") {
  const Read read = read_all("1\n2\n# reset\n3\n#reset\n  #  reset  \r\n\n# note\n4\n5\n# reset\n");
  CHECK(read.first_values == std::vector<float>{1, 2, 3, 4, 5});
  CHECK(read.resets == std::vector<size_t>{0, 0, 1, 2, 0});
  CHECK(read.trailing_resets == 1);
  CHECK(read_all("# reset\n1\n").resets == std::vector<size_t>{1});
}

TEST_CASE("reset marker: a blank line or another comment is no marker", "[replay]") {
  const Read read =
      read_all("1\n\n\n2\n# resetting the plant is not a marker\n# reset_count 3\n3\n");
  CHECK(read.resets == std::vector<size_t>{0, 0, 0});
}

TEST_CASE(
    "reset marker: a comment that starts with the word reset but is not the marker is refused",
    "[replay]") {
  for (const char* comment :
       {"# Reset", "# RESET", "# reset here", "# reset: episode 2", "#reset."}) {
    INFO(comment);
    CHECK_THROWS_WITH(read_all(std::string("1\n") + comment + "\n2\n"),
                      Contains("obs.csv:2: '") &&
                          Contains("' is not the reset marker: write '# reset' alone on its line "
                                   "to reset the policy there, or reword the comment"));
  }
}

TEST_CASE("reset marker: the header row may follow it again, as to_csv writes it", "[replay]") {
  std::istringstream in(",p\n0,1\n# reset\n,p\n0,2\n");
  ObservationCsv csv(in, "obs.csv", 1);
  std::vector<float> row;
  REQUIRE(csv.next(row));
  CHECK(row == std::vector<float>{1});
  CHECK(csv.resets_before_row() == 0);
  REQUIRE(csv.next(row));
  CHECK(row == std::vector<float>{2});
  CHECK(csv.resets_before_row() == 1);
  CHECK(csv.line_number() == 5);
  CHECK_FALSE(csv.next(row));
}

}  // namespace
}  // namespace flipnet::tools

// compare_actions ACTUAL.csv EXPECTED.csv TOLERANCE: the golden check. The error of a case is
// max |a - e| over every step and action, divided by max(1e-3, max |e| over the case)
// (tests/golden/README.md says why this scale); it must not exceed TOLERANCE, and a row count
// or width mismatch fails outright.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

bool read_rows(const char* path, std::vector<std::vector<double>>* rows) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "compare_actions: cannot open %s\n", path);
    return false;
  }
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> row;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) {
      char* end = nullptr;
      row.push_back(std::strtod(field.c_str(), &end));
      if (end == field.c_str()) {
        std::fprintf(stderr, "compare_actions: %s: bad number '%s'\n", path, field.c_str());
        return false;
      }
    }
    rows->push_back(row);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: compare_actions ACTUAL.csv EXPECTED.csv TOLERANCE\n");
    return 2;
  }
  std::vector<std::vector<double>> actual, expected;
  if (!read_rows(argv[1], &actual) || !read_rows(argv[2], &expected)) return 1;
  const double tolerance = std::strtod(argv[3], nullptr);
  if (actual.size() != expected.size() || actual.empty()) {
    std::fprintf(stderr, "compare_actions: %zu rows, expected %zu\n", actual.size(),
                 expected.size());
    return 1;
  }
  double scale = 1e-3, worst = 0.0;
  size_t worst_row = 0;
  for (size_t r = 0; r < expected.size(); ++r) {
    if (actual[r].size() != expected[r].size()) {
      std::fprintf(stderr, "compare_actions: row %zu has %zu values, expected %zu\n", r + 1,
                   actual[r].size(), expected[r].size());
      return 1;
    }
    for (size_t i = 0; i < expected[r].size(); ++i) {
      scale = std::fmax(scale, std::fabs(expected[r][i]));
      const double error = std::fabs(actual[r][i] - expected[r][i]);
      if (!(error <= worst)) {
        worst = error;
        worst_row = r + 1;
      }
    }
  }
  const double relative = worst / scale;
  std::printf("golden: %zu steps, worst relative error %.3g (row %zu), tolerance %.3g\n",
              expected.size(), relative, worst_row, tolerance);
  return relative <= tolerance ? 0 : 1;
}

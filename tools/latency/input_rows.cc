#include "tools/latency/input_rows.h"

#include <algorithm>
#include <fstream>

#include "tools/common/observation_csv.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools::latency {
namespace {

uint64_t splitmix64(uint64_t* state) {
  uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Uniform in [-1, 1] from the top 53 bits.
double unit_interval(uint64_t* state) {
  const double u = static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;
  return 2.0 * u - 1.0;
}

}  // namespace

InputRows random_input_rows(const Model& model, size_t count, uint64_t seed) {
  InputRows rows;
  rows.width = model.obs_dim;
  rows.source = "random (seed " + std::to_string(seed) + ")";
  count = std::max<size_t>(1, std::min(count, kMaxRandomRows));
  rows.values.resize(count * model.obs_dim);
  uint64_t state = seed;
  for (size_t r = 0; r < count; ++r) {
    for (uint32_t d = 0; d < model.obs_dim; ++d) {
      const double x = unit_interval(&state);
      const double scale = model.input_scale != nullptr ? model.input_scale[d] : 1.0;
      const double shift = model.input_shift != nullptr ? model.input_shift[d] : 0.0;
      // A zero scale would make every input the same: then x itself is as good as anything.
      const double obs = scale != 0.0 ? x / scale - shift : x - shift;
      rows.values[r * model.obs_dim + d] = static_cast<float>(obs);
    }
  }
  return rows;
}

InputRows csv_input_rows(const Model& model, const std::string& path,
                         const ObservationCsvOptions& options) {
  std::ifstream in(path);
  if (!in) throw ToolError("--input " + path + ": cannot open for reading");
  InputRows rows;
  rows.width = model.obs_dim;
  rows.source = path;
  ObservationCsv csv(in, path, model.obs_dim, options);
  std::vector<float> row;
  std::vector<uint8_t> reset_before;
  while (csv.next(row)) {
    rows.values.insert(rows.values.end(), row.begin(), row.end());
    rows.lines.push_back(csv.line_number());
    reset_before.push_back(csv.resets_before_row() > 0 ? 1 : 0);
    if (csv.resets_before_row() > 0) rows.reset_lines.push_back(csv.line_number());
  }
  if (rows.count() == 0) throw ToolError("--input " + path + ": no observation rows");
  if (!rows.reset_lines.empty()) {
    reset_before[0] = 1;
    rows.reset_before = std::move(reset_before);
  }
  return rows;
}

}  // namespace flipnet::tools::latency

// The observations a latency run feeds the policy, prepared before the timed loop so that no
// parsing or allocation happens inside it: a recorded stream (observation CSV, cycled when
// shorter than the run) or seeded random values within the model's input scale.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/model.h"
#include "tools/common/observation_csv.h"

namespace flipnet::tools::latency {

struct InputRows {
  uint32_t width = 0;         // obs_dim
  std::vector<float> values;  // count() rows of width floats, row-major
  std::string source;         // "random (seed 1)" or the CSV path
  std::vector<size_t> lines;  // CSV: the line of each row, for error messages
  // CSV with "# reset" markers: 1 for each row that starts an episode (the first row, since the
  // cycled stream comes back to it, and each row after a marker); empty without markers.
  // reset_lines: the lines of the rows after a marker, for messages.
  std::vector<uint8_t> reset_before;
  std::vector<size_t> reset_lines;

  size_t count() const { return width == 0 ? 0 : values.size() / width; }
  // Row `step` of the cycled stream.
  const float* row(size_t step) const { return values.data() + (step % count()) * width; }
  // A new episode starts at step `step` of the cycled stream.
  bool starts_episode(size_t step) const {
    return !reset_before.empty() && reset_before[step % count()] != 0;
  }
};

// Random rows are drawn this many at most, then cycled: a long run does not need one row per
// step, and a bounded table keeps the input's memory small next to the model's.
constexpr size_t kMaxRandomRows = 4096;

// The network sees (obs + shift) * scale, so network inputs uniform in [-1, 1] are observations
// x / scale - shift (x in [-1, 1] itself where the blob has no scale). splitmix64 drives it, so
// a seed gives the same rows on every platform.
InputRows random_input_rows(const Model& model, size_t count, uint64_t seed);

// Every row of an observation CSV (tools/common/observation_csv.h, docs/replay.md) and where its
// "# reset" markers start episodes; throws ToolError naming the line and field of a bad row, or
// for a stream without rows.
InputRows csv_input_rows(const Model& model, const std::string& path,
                         const ObservationCsvOptions& options = {});

}  // namespace flipnet::tools::latency

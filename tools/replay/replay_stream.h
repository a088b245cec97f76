// flipnet-replay's work, apart from its command line: observation rows from a stream through a
// loaded policy, one action row out per step (docs/replay.md). main.cc opens the files; the fuzz
// target tests/fuzz/replay_cli_fuzzer.cc feeds it a blob and a CSV from memory.
#pragma once

#include <cstddef>
#include <istream>
#include <ostream>
#include <string>

#include "ports/linux/loaded_policy.h"
#include "tools/common/observation_csv.h"
#include "tools/replay/step_times.h"

namespace flipnet::tools {

struct ReplayResult {
  size_t resets = 0;   // reset markers copied to the output
  std::string layout;  // ObservationCsv::layout()
  StepTimes step_times;
};

// Steps `loaded` through every row of `input` (named `input_name` in messages), resetting it at
// each "# reset" marker, and writes each action row and each marker to `output` (named
// `output_name`). Throws ToolError on a bad row, a step the runtime refuses, an input without
// rows, or a write error.
ReplayResult replay_observations(linux_port::LoadedPolicy& loaded, std::istream& input,
                                 const std::string& input_name, const ObservationCsvOptions& csv,
                                 std::ostream& output, const std::string& output_name);

}  // namespace flipnet::tools

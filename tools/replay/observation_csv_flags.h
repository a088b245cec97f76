// The command-line flags that settle what an observation CSV's first line and first column are
// (docs/replay.md), for every tool that reads one: flipnet-replay and flipnet-latency.
#pragma once

#include <CLI/CLI.hpp>

#include "tools/replay/observation_csv.h"

namespace flipnet::tools {

struct ObservationCsvFlags {
  bool header = false;
  bool no_header = false;
  bool index_column = false;

  ObservationCsvOptions options() const;
};

// --header and --no-header (each refusing the other) and --index-column.
void add_observation_csv_flags(CLI::App& app, ObservationCsvFlags* flags);

}  // namespace flipnet::tools

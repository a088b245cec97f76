// The command-line flags that settle what an observation CSV's first line and first column are
// (docs/replay.md), for every tool that reads one: flipnet-replay and flipnet-latency. Inline:
// every translation unit that includes CLI11 compiles its validators again, so the flags live in
// the tools' main.cc, which include it anyway.
#pragma once

#include <CLI/CLI.hpp>

#include "tools/common/observation_csv.h"

namespace flipnet::tools {

struct ObservationCsvFlags {
  bool header = false;
  bool no_header = false;
  bool index_column = false;

  ObservationCsvOptions options() const {
    using Header = ObservationCsvOptions::Header;
    ObservationCsvOptions options;
    options.header = header ? Header::kPresent : no_header ? Header::kAbsent : Header::kDetect;
    options.index_column = index_column;
    return options;
  }
};

// --header and --no-header (each refusing the other) and --index-column.
inline void add_observation_csv_flags(CLI::App& app, ObservationCsvFlags* flags) {
  auto* header = app.add_flag("--header", flags->header,
                              "The input's first non-comment line is a header row (default: when "
                              "it holds names and no numbers)");
  app.add_flag("--no-header", flags->no_header, "The input's first non-comment line is data")
      ->excludes(header);
  app.add_flag("--index-column", flags->index_column,
               "The first field of every input line is an index (pandas' to_csv default), not "
               "read");
}

}  // namespace flipnet::tools

#include "tools/replay/observation_csv_flags.h"

namespace flipnet::tools {

ObservationCsvOptions ObservationCsvFlags::options() const {
  using Header = ObservationCsvOptions::Header;
  ObservationCsvOptions options;
  options.header = header ? Header::kPresent : no_header ? Header::kAbsent : Header::kDetect;
  options.index_column = index_column;
  return options;
}

void add_observation_csv_flags(CLI::App& app, ObservationCsvFlags* flags) {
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

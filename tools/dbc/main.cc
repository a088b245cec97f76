// flipnet-dbc: shows what the DBC reader makes of a file, the way the exporter will see it.
//   flipnet-dbc FILE                  every message and its signals
//   flipnet-dbc FILE --message NAME   one message (by name or CAN id) with comments and values
// Warnings (a signal outside its message, a stale comment, a missing ';') go to stderr; with
// --strict they make the exit status 1. Errors: "flipnet-dbc: error: FILE:LINE: ...", status 1.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "tools/dbc/dbc_listing.h"
#include "tools/dbc/dbc_lookup.h"
#include "tools/dbc/dbc_reader.h"

namespace {

struct Options {
  std::string file;
  std::string message;
  bool strict = false;
  bool quiet = false;
};

int run(const Options& options) {
  namespace ft = flipnet::tools;
  const ft::DbcDatabase db = ft::read_dbc_file(options.file);
  if (options.message.empty())
    std::cout << ft::format_dbc_listing(db);
  else
    std::cout << ft::format_dbc_message(ft::find_message(db, options.message));
  std::cout.flush();
  if (!options.quiet)
    for (const std::string& warning : db.warnings)
      std::fprintf(stderr, "flipnet-dbc: warning: %s\n", warning.c_str());
  if (options.strict && !db.warnings.empty()) {
    std::fprintf(stderr, "flipnet-dbc: %zu warnings and --strict\n", db.warnings.size());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"List the messages and signals of a DBC file as flipnet's exporter reads them"};
  Options options;
  app.add_option("file", options.file, "DBC file")->required();
  app.add_option("--message,-m", options.message,
                 "Show only this message, by name or CAN id (decimal or 0x hex)");
  app.add_flag("--strict", options.strict, "Exit with status 1 if the file has warnings");
  app.add_flag("--quiet,-q", options.quiet, "Do not print warnings");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flipnet-dbc: error: %s\n", e.what());
    return 1;
  }
}

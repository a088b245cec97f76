// How every host tool's main() ends, in one place: CLI11's --help (and --version) as CLI11 prints
// them; a parse error or a ToolError as "NAME: error: ..." with exit status 1; anything else as
// "NAME: error: internal: ...". `run` does the tool's work and returns its exit status.
#pragma once

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "tools/common/tool_error.h"

namespace flipnet::tools {

template <typename Run>
int run_tool(const char* name, CLI::App& app, int argc, char** argv, Run run) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << name << ": error: " << e.what() << " (see --help)\n";
    return 1;
  }
  try {
    return run();
  } catch (const ToolError& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << name << ": error: internal: " << e.what() << "\n";
  }
  return 1;
}

}  // namespace flipnet::tools

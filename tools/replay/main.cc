// flipnet-replay: streams a recorded observation CSV through a blob with the same runtime API the
// ECU firmware uses (BlobView -> Model -> Policy::step), one row per control step, and writes
// one action row per step; a "# reset" line resets the policy there and is copied to the output.
// The layout read and the per-step compute time are summarised on stderr (docs/replay.md).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "ports/linux/loaded_policy.h"
#include "ports/linux/monotonic_clock.h"
#include "tools/common/file_io.h"
#include "tools/common/observation_csv.h"
#include "tools/common/observation_csv_flags.h"
#include "tools/common/tool_error.h"
#include "tools/common/tool_main.h"

namespace {

using flipnet::tools::ToolError;

struct Options {
  std::string model;
  std::string input;
  std::string output = "-";
  bool force = false;
  bool skip_self_test = false;
  bool quiet = false;
  flipnet::tools::ObservationCsvFlags csv;
};

void write_resets(std::ostream& output, size_t count) {
  for (size_t i = 0; i < count; ++i) output << "# reset\n";
}

double percentile(std::vector<double> sorted_values, double p) {
  if (sorted_values.empty()) return 0.0;
  std::sort(sorted_values.begin(), sorted_values.end());
  const size_t index = static_cast<size_t>(p * static_cast<double>(sorted_values.size() - 1) + 0.5);
  return sorted_values[std::min(index, sorted_values.size() - 1)];
}

int run(const Options& options) {
  flipnet::linux_port::LoadedPolicy loaded;
  char error[512];
  if (!loaded.load(options.model.c_str(), !options.skip_self_test, error, sizeof error))
    throw ToolError(error);
  const auto& model = loaded.model();

  const std::string input_name = options.input == "-" ? "stdin" : options.input;
  std::ifstream input_file;
  std::istream* input = &std::cin;
  if (options.input != "-") {
    input_file.open(options.input);
    if (!input_file) throw ToolError(options.input + ": cannot open for reading");
    input = &input_file;
  }

  // Actions go to a temporary file renamed at the end, so a failed run leaves no partial output.
  // Anything but a regular file (a device such as /dev/null, a pipe) is written in place.
  std::ofstream output_file;
  std::string temporary;
  if (options.output != "-") {
    flipnet::tools::check_outputs_free({{"--output", options.output}}, options.force,
                                       /*devices_allowed=*/true);
    const auto kind = std::filesystem::status(options.output).type();
    const bool regular = kind == std::filesystem::file_type::not_found ||
                         kind == std::filesystem::file_type::regular;
    temporary = regular ? options.output + ".partial" : "";
    const std::string& target = regular ? temporary : options.output;
    output_file.open(target, std::ios::trunc);
    if (!output_file) throw ToolError(target + ": cannot open for writing");
  }
  std::ostream& output = options.output == "-" ? std::cout : output_file;

  flipnet::tools::ObservationCsv rows(*input, input_name, model.obs_dim, options.csv.options());
  std::vector<float> observation;
  std::vector<float> action(model.action_dim);
  std::vector<double> step_us;
  size_t resets = 0;
  char number[32];
  try {
    while (rows.next(observation)) {
      if (rows.resets_before_row() > 0) {
        loaded.policy().reset();
        write_resets(output, rows.resets_before_row());
        resets += rows.resets_before_row();
      }
      const int64_t start = flipnet::linux_port::monotonic_ns();
      const flipnet::Status status = loaded.policy().step({observation.data(), observation.size()},
                                                          {action.data(), action.size()});
      const int64_t stop = flipnet::linux_port::monotonic_ns();
      if (!status.ok()) {
        char reason[160];
        throw ToolError(input_name + ":" + std::to_string(rows.line_number()) + ": " +
                        flipnet::format_status(status, reason, sizeof reason));
      }
      step_us.push_back(static_cast<double>(stop - start) / 1000.0);
      for (uint32_t i = 0; i < model.action_dim; ++i) {
        std::snprintf(number, sizeof number, "%.9g", static_cast<double>(action[i]));
        if (i > 0) output << ',';
        output << number;
      }
      output << '\n';
    }
    if (step_us.empty()) throw ToolError(input_name + ": no observation rows");
    write_resets(output, rows.resets_before_row());
    resets += rows.resets_before_row();
    output.flush();
    if (!output) throw ToolError(options.output + ": write failed");
  } catch (...) {
    if (!temporary.empty()) {
      output_file.close();
      std::filesystem::remove(temporary);
    }
    throw;
  }
  if (!temporary.empty()) {
    output_file.close();
    std::filesystem::rename(temporary, options.output);
  }
  if (!options.quiet) {
    const std::string reset_count =
        resets > 0 ? ", " + std::to_string(resets) + " reset" + (resets == 1 ? "" : "s") : "";
    std::fprintf(stderr,
                 "flipnet-replay: %s: %s; %zu steps%s; obs_dim %u, action_dim %u, arena %zu "
                 "bytes; step time median %.2f us, p99 %.2f us, max %.2f us\n",
                 input_name.c_str(), rows.layout().c_str(), step_us.size(), reset_count.c_str(),
                 model.obs_dim, model.action_dim, loaded.arena_size(), percentile(step_us, 0.5),
                 percentile(step_us, 0.99), percentile(step_us, 1.0));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Replay an observation CSV through a FlipNet blob and write one action row per step "
      "(formats: docs/replay.md)"};
  Options options;
  app.add_option("model", options.model, "Model blob (.flip)")->required();
  app.add_option("--input,-i", options.input,
                 "Observation CSV, one row per step ('-' = stdin); '# reset' lines reset the "
                 "policy")
      ->required();
  app.add_option("--output,-o", options.output, "Action CSV to write ('-' = stdout)");
  app.add_flag("--force", options.force, "Overwrite an existing output file");
  flipnet::tools::add_observation_csv_flags(app, &options.csv);
  app.add_flag("--skip-self-test", options.skip_self_test,
               "Do not run the blob's self-test at load");
  app.add_flag("--quiet,-q", options.quiet, "No summary on stderr");
  return flipnet::tools::run_tool("flipnet-replay", app, argc, argv, [&] { return run(options); });
}

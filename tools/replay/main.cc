// flipnet-replay: streams a recorded observation CSV through a blob with the same runtime API the
// ECU firmware uses (BlobView -> Model -> Policy::step), one row per control step, and writes
// one action row per step; a "# reset" line resets the policy there and is copied to the output.
// The layout read and the per-step compute time are summarised on stderr (docs/replay.md).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "ports/linux/loaded_policy.h"
#include "tools/common/file_io.h"
#include "tools/common/observation_csv_flags.h"
#include "tools/common/streamed_output.h"
#include "tools/common/tool_error.h"
#include "tools/common/tool_main.h"
#include "tools/replay/replay_stream.h"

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

  // A regular file is written beside the output and moved into place at the end, so a failed or
  // interrupted run leaves no partial output (streamed_output.h).
  std::unique_ptr<flipnet::tools::StreamedOutput> output_file;
  if (options.output != "-") {
    flipnet::tools::check_outputs_free({{"--output", options.output}}, options.force,
                                       /*devices_allowed=*/true);
    output_file = std::make_unique<flipnet::tools::StreamedOutput>(options.output, options.force);
  }
  std::ostream& output = output_file ? output_file->stream() : std::cout;
  const std::string output_name = options.output == "-" ? "stdout" : options.output;
  const flipnet::tools::ReplayResult result = flipnet::tools::replay_observations(
      loaded, *input, input_name, options.csv.options(), output, output_name);
  if (output_file) output_file->commit();
  if (!options.quiet) {
    const size_t resets = result.resets;
    const std::string reset_count =
        resets > 0 ? ", " + std::to_string(resets) + " reset" + (resets == 1 ? "" : "s") : "";
    const flipnet::tools::StepTimes& times = result.step_times;
    std::fprintf(stderr,
                 "flipnet-replay: %s: %s; %zu steps%s; obs_dim %u, action_dim %u, arena %zu "
                 "bytes; step time median %.2f us, p99 %.2f us, max %.2f us\n",
                 input_name.c_str(), result.layout.c_str(), times.count(), reset_count.c_str(),
                 model.obs_dim, model.action_dim, loaded.arena_size(), times.percentile_us(0.5),
                 times.percentile_us(0.99), times.max_us());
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

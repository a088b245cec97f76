// A recorded stream of several episodes ("# reset" lines, docs/replay.md) is stepped as
// flipnet-replay steps it: the policy is reset before the row after each marker and when the
// cycled stream comes back to its first row, outside the timed region.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "ports/linux/loaded_policy.h"
#include "tools/latency/input_rows.h"
#include "tools/latency/step_measurement.h"

namespace latency = flipnet::tools::latency;
namespace lp = flipnet::linux_port;

namespace {

const char* const kLaneKeeping = FLIPNET_SOURCE_DIR "/models/lane-keeping/flipnet.flip";

// Rows 0..count-1 of a deterministic stream, two values each, as CSV lines.
std::vector<std::string> stream(int first, int count) {
  std::vector<std::string> lines;
  for (int i = first; i < first + count; ++i) {
    char line[64];
    std::snprintf(line, sizeof line, "%.6f,%.6f", 0.02 * i - 0.3, 0.1 - 0.007 * i);
    lines.push_back(line);
  }
  return lines;
}

std::string write_csv(const std::string& name, const std::vector<std::string>& lines) {
  const std::string path = std::string(FLIPNET_BINARY_DIR) + "/" + name;
  std::ofstream out(path);
  for (const std::string& line : lines) out << line << '\n';
  return path;
}

// The last action of `steps` steps over `rows` through measure_steps.
std::vector<float> last_action(lp::LoadedPolicy& loaded, const latency::InputRows& rows,
                               size_t steps) {
  loaded.policy().reset();
  latency::MeasureConfig config;
  config.steps = steps;
  latency::MeasuredRun run(steps, false, loaded.model().action_dim);
  latency::measure_steps(loaded.policy(), rows, config, &run);
  REQUIRE_FALSE(run.failed);
  return run.action;
}

}  // namespace

TEST_CASE("a '# reset' line starts an episode: the steps after it equal a fresh run", "[inputs]") {
  lp::LoadedPolicy loaded;
  char error[256];
  REQUIRE(loaded.load(kLaneKeeping, true, error, sizeof error));
  const std::vector<std::string> first = stream(0, 25), second = stream(100, 20);
  std::vector<std::string> episodes = {"# two episodes"};
  episodes.insert(episodes.end(), first.begin(), first.end());
  episodes.push_back("# reset");
  episodes.insert(episodes.end(), second.begin(), second.end());
  std::vector<std::string> joined(first);
  joined.insert(joined.end(), second.begin(), second.end());

  const latency::InputRows marked =
      latency::csv_input_rows(loaded.model(), write_csv("two_episodes.csv", episodes));
  REQUIRE(marked.count() == 45);
  CHECK(marked.starts_episode(0));
  CHECK(marked.starts_episode(25));
  CHECK(marked.starts_episode(45));  // the cycled stream's first row again
  CHECK_FALSE(marked.starts_episode(24));
  CHECK_FALSE(marked.starts_episode(26));
  CHECK(marked.reset_lines == std::vector<size_t>{28});  // the row after the marker

  const latency::InputRows plain =
      latency::csv_input_rows(loaded.model(), write_csv("one_episode.csv", joined));
  CHECK(plain.reset_before.empty());
  CHECK_FALSE(plain.starts_episode(0));
  const latency::InputRows fresh =
      latency::csv_input_rows(loaded.model(), write_csv("second_episode.csv", second));

  // The window (obs_len 16) still holds rows of the first episode 15 rows into the second.
  const std::vector<float> after_marker = last_action(loaded, marked, 25 + 15);
  CHECK(after_marker == last_action(loaded, fresh, 15));
  CHECK(after_marker != last_action(loaded, plain, 25 + 15));
  // Cycled past the end: the stream starts again from a reset policy.
  CHECK(last_action(loaded, marked, 45 + 10) == last_action(loaded, marked, 10));
}

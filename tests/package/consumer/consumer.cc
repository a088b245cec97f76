// A firmware's first program against the installed package: load a blob file, step the policy
// over an observation CSV (one row per control period, '#' lines skipped) and print each step's
// actions as flipnet-replay does ("%.9g", comma-separated), and encode them into the blob's CAN
// action frames as an ECU would send them. stderr gets a one-line summary.
// Usage: flipnet-consumer BLOB OBSERVATIONS.csv
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "ports/linux/loaded_policy.h"
#include "runtime/can/action_frames.h"
#include "runtime/can/can_frame.h"
#include "runtime/can/io_binding.h"
#include "runtime/policy.h"
#include "runtime/status.h"

namespace {

// One CSV row of floats, read as flipnet-replay reads them: strtod, then rounded to float.
bool parse_row(const std::string& line, std::vector<float>* row) {
  row->clear();
  const char* cursor = line.c_str();
  while (true) {
    char* end = nullptr;
    const double value = std::strtod(cursor, &end);
    if (end == cursor) return false;
    row->push_back(static_cast<float>(value));
    if (*end == '\0' || *end == '\r') return true;
    if (*end != ',') return false;
    cursor = end + 1;
  }
}

int fail(const char* what, const flipnet::Status& status) {
  char reason[160];
  std::fprintf(stderr, "flipnet-consumer: %s: %s\n", what,
               flipnet::format_status(status, reason, sizeof reason));
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: flipnet-consumer BLOB OBSERVATIONS.csv\n");
    return 2;
  }
  flipnet::linux_port::LoadedPolicy loaded;
  char error[512];
  if (!loaded.load(argv[1], /*self_test=*/true, error, sizeof error)) {
    std::fprintf(stderr, "flipnet-consumer: %s\n", error);
    return 1;
  }
  const flipnet::Model& model = loaded.model();

  flipnet::can::IoBinding binding;
  flipnet::can::ActionFrames action_frames;
  std::vector<flipnet::can::CanFrame> frames;
  flipnet::Status status = flipnet::can::prepare_io_binding(loaded.view(), model, &binding);
  if (!status.ok()) return fail("CAN binding", status);
  status = action_frames.init(binding);
  if (!status.ok()) return fail("action frames", status);
  frames.resize(action_frames.frame_count());

  std::ifstream input(argv[2]);
  if (!input) {
    std::fprintf(stderr, "flipnet-consumer: %s: cannot open for reading\n", argv[2]);
    return 1;
  }
  std::vector<float> observation;
  std::vector<float> action(model.action_dim);
  std::string line;
  size_t steps = 0;
  size_t frames_sent = 0;
  for (size_t line_number = 1; std::getline(input, line); ++line_number) {
    if (line.empty() || line[0] == '#') continue;
    if (!parse_row(line, &observation) || observation.size() != model.obs_dim) {
      std::fprintf(stderr, "flipnet-consumer: %s:%zu: not %u numbers\n", argv[2], line_number,
                   static_cast<unsigned>(model.obs_dim));
      return 1;
    }
    status = loaded.policy().step({observation.data(), observation.size()},
                                  {action.data(), action.size()});
    if (!status.ok()) return fail("step", status);
    for (size_t i = 0; i < action.size(); ++i)
      std::printf(i == 0 ? "%.9g" : ",%.9g", static_cast<double>(action[i]));
    std::printf("\n");
    flipnet::can::EncodeReport report;
    status = action_frames.encode_actions({action.data(), action.size()},
                                          {frames.data(), frames.size()}, &report);
    if (!status.ok()) return fail("encode", status);
    frames_sent += report.frame_count;
    ++steps;
  }
  std::fprintf(stderr, "flipnet-consumer: %zu steps, %zu action frames\n", steps, frames_sent);
  return steps > 0 ? 0 : 1;
}

// flipnet-latency itself, run as a user would: on the benchmark's small model, 2000 steps with
// --json, --csv and --svg. The JSON has every field, 2000 steps, no page fault or heap call and
// ordered statistics; the CSV has one line per step; the SVG is well formed; an existing output
// is kept without --force and replaced with it. Then a periodic, cold-cache run on a recorded
// stream.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/support/minimal_xml.h"

namespace {

const std::string kTool = FLIPNET_LATENCY_COMMAND;  // behind the emulator in a cross build
const std::string kWork = FLIPNET_LATENCY_WORK_DIR;
const std::string kSource = FLIPNET_SOURCE_DIR;

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

Result run(const std::string& arguments) {
  Result result;
  const std::string command = kTool + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void fresh_directory(const std::string& path) {
  REQUIRE(std::system(("rm -rf '" + path + "' && mkdir -p '" + path + "'").c_str()) == 0);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

}  // namespace

TEST_CASE("2000 steps of the small model: JSON, CSV and SVG", "[end-to-end]") {
  const std::string dir = kWork + "/small";
  fresh_directory(dir);
  const std::string outputs =
      " --json " + dir + "/run.json --csv " + dir + "/run.csv --svg " + dir + "/run.svg";
  const std::string args =
      kSource + "/models/benchmark/small.flip --steps 2000 --budget-us 1000" + outputs;
  const Result result = run(args);
  INFO(result.output);
  REQUIRE(result.status == 0);
  CHECK(result.output.find("step time (us): min ") != std::string::npos);
  CHECK(result.output.find("# histogram of step time: bin ") != std::string::npos);

  const nlohmann::json j = nlohmann::json::parse(read(dir + "/run.json"));
  for (const char* field : {"p50_us",
                            "p99_us",
                            "p999_us",
                            "max_us",
                            "mean_us",
                            "min_us",
                            "p90_us",
                            "stddev_us",
                            "steps",
                            "warmup",
                            "page_faults",
                            "heap_calls",
                            "misses",
                            "budget_us",
                            "arena_bytes",
                            "blob_bytes",
                            "peak_rss_kib",
                            "model",
                            "build",
                            "machine",
                            "date",
                            "histogram",
                            "realtime",
                            "first_miss_index",
                            "clock_overhead_ns"})
    CHECK(j.contains(field));
  CHECK(j["mode"] == "step");
  CHECK(j["steps"] == 2000);
  CHECK(j["warmup"] == 1000);
  CHECK(j["page_faults"] == 0);
  CHECK(j["heap_calls"] == 0);
  CHECK(j["budget_us"] == 1000.0);
  const double min = j["min_us"], p50 = j["p50_us"], p90 = j["p90_us"], p99 = j["p99_us"];
  const double p999 = j["p999_us"], max = j["max_us"], mean = j["mean_us"];
  CHECK(min > 0.0);
  CHECK(p50 >= min);
  CHECK(p90 >= p50);
  CHECK(p99 >= p90);
  CHECK(p999 >= p99);
  CHECK(max >= p999);
  CHECK(mean >= min);
  CHECK(mean <= max);
  CHECK(j["model"]["obs_dim"] == 10);
  CHECK(j["model"]["obs_len"] == 10);
  CHECK(j["model"]["action_dim"] == 2);
  CHECK(j["model"]["architecture"] == "flipnet");
  CHECK(j["model"]["layer_widths"] == nlohmann::json::array({256, 256, 2}));
  CHECK(j["arena_bytes"].get<int64_t>() > 0);
  CHECK(j["peak_rss_kib"].get<int64_t>() > 0);
  CHECK(j["build"]["target"] == "portable");
  CHECK(!j["machine"]["cpu"].get<std::string>().empty());
  uint64_t binned = j["histogram"]["overflow"];
  for (const auto& bin : j["histogram"]["bins"]) binned += bin[1].get<uint64_t>();
  CHECK(binned == 2000);

  const std::vector<std::string> csv = lines(read(dir + "/run.csv"));
  REQUIRE(csv.size() == 2000);
  for (size_t i = 0; i < csv.size(); ++i) {
    long long index = -1, ns = -1;
    REQUIRE(std::sscanf(csv[i].c_str(), "%lld,%lld", &index, &ns) == 2);
    CHECK(index == static_cast<long long>(i));
    CHECK(ns > 0);
  }

  const flipnet::testing::XmlSummary xml = flipnet::testing::summarize_xml(read(dir + "/run.svg"));
  CHECK(xml.error.empty());
  CHECK(xml.root == "svg");

  // The same outputs again: refused by name, the files as they were; then replaced with --force.
  const std::string before = read(dir + "/run.json");
  const Result again = run(args);
  CHECK(again.status == 1);
  CHECK(again.output.find("flipnet-latency: error: --json " + dir +
                          "/run.json: exists; pass --force to replace it") != std::string::npos);
  CHECK(read(dir + "/run.json") == before);
  const Result svg_only =
      run(kSource + "/models/benchmark/small.flip --steps 10 --svg " + dir + "/run.svg");
  CHECK(svg_only.status == 1);
  CHECK(svg_only.output.find("--svg " + dir + "/run.svg: exists") != std::string::npos);
  const Result forced =
      run(kSource + "/models/benchmark/small.flip --steps 500 --force -q" + outputs);
  INFO(forced.output);
  CHECK(forced.status == 0);
  CHECK(nlohmann::json::parse(read(dir + "/run.json"))["steps"] == 500);
}

TEST_CASE("a periodic cold-cache run on a recorded stream", "[end-to-end]") {
  const std::string dir = kWork + "/periodic";
  fresh_directory(dir);
  const Result result =
      run(kSource + "/models/lane-keeping/flipnet.flip --input " + kSource +
          "/models/lane-keeping/flipnet-observations.csv --steps 400 --warmup 20 --period-us "
          "500 --cold-cache --evict-bytes 8388608 --bin-ns 250 --json " +
          dir + "/run.json --csv " + dir + "/run.csv -q");
  INFO(result.output);
  REQUIRE(result.status == 0);
  // --quiet: no summary; a refused mlockall (without privileges) would still warn.
  CHECK(result.output.find("step time (us)") == std::string::npos);
  CHECK(result.output.find("during the measured steps") == std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(read(dir + "/run.json"));
  CHECK(j["steps"] == 400);
  CHECK(j["period_us"] == 500.0);
  CHECK(j["cold_cache"] == true);
  CHECK(j["evict_bytes"] == 8388608);
  CHECK(j["histogram"]["bin_us"] == 0.25);
  CHECK(j["input"]["rows"] == 300);  // cycled: 420 steps on 300 rows
  CHECK(j["page_faults"] == 0);
  CHECK(j["heap_calls"] == 0);
  REQUIRE(j["wake_latency"].is_object());
  CHECK(j["wake_latency"]["count"] == 400);
  CHECK(j["wake_latency"]["min_us"].get<double>() >= 0.0);
  const std::vector<std::string> csv = lines(read(dir + "/run.csv"));
  REQUIRE(csv.size() == 400);
  long long index = -1, step = -1, wake = -1;
  CHECK(std::sscanf(csv[399].c_str(), "%lld,%lld,%lld", &index, &step, &wake) == 3);
  CHECK(index == 399);
  CHECK(step > 0);
  CHECK(wake >= 0);
}

// GOPS run folders: the two real runs in tests/fixtures/third_party, the multi-iteration fixture
// (highest iteration, _opt files, explicit choice) and clear errors for broken config files.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "tests/checkpoint/test_support.h"
#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/gops_run.h"

namespace flipnet::tools {
namespace {

using Catch::Contains;
namespace fs = std::filesystem;

TEST_CASE("GOPS: DDPG gym_pendulum run") {
  const GopsRun run = read_gops_run(testing::third_party_fixture("gops/ddpg_gym_pendulum"));
  const GopsConfig& c = run.config;
  CHECK(c.obs_dim == 3);
  CHECK(c.action_dim == 1);
  CHECK(c.action_high == std::vector<double>{2.0});
  CHECK(c.action_low == std::vector<double>{-2.0});
  CHECK(c.policy_func_type == "MLP");
  CHECK(c.policy_func_name == "DetermPolicy");
  CHECK(c.hidden_sizes == std::vector<int>{64, 64});
  CHECK(c.hidden_activation == "relu");
  CHECK(c.output_activation == "linear");
  CHECK(c.obs_scale.empty());
  CHECK(c.obs_shift.empty());
  CHECK_FALSE(c.lips_eps.has_value());
  CHECK_FALSE(c.squash_action.has_value());
  CHECK(c.iteration_file == "apprfunc_8000.pkl");

  CHECK(run.tensors.size() == 28);  // the whole container, prefixes kept
  const Tensor& w = run.tensors.at("policy.pi.0.weight");
  CHECK(w.shape == std::vector<int64_t>{64, 3});
  CHECK(w.source_dtype == "float32");
  // Reference values from torch.load in PyTorch 1.13.
  CHECK(w.values.front() == -0.41249796748161316);
  CHECK(w.values.back() == -0.6079643964767456);
  double sum = 0;
  for (double v : w.values) sum += v;
  CHECK(std::abs(sum - 3.477682864642702) < 1e-12);
  CHECK(run.tensors.at("policy.pi.4.bias").values == std::vector<double>{0.0009431286016479135});
  CHECK(run.tensors.at("policy.act_high_lim").values == std::vector<double>{2.0});
  CHECK(run.tensors.count("policy_target.pi.0.weight") == 1);
  CHECK(run.tensors.count("q.q.0.weight") == 1);
}

TEST_CASE("GOPS: INFADP veh3dofconti run with per-observation obs_scale") {
  const GopsRun run = read_gops_run(testing::third_party_fixture("gops/infadp_veh3dofconti"));
  const GopsConfig& c = run.config;
  CHECK(c.obs_dim == 26);
  CHECK(c.action_dim == 2);
  CHECK(c.action_high == std::vector<double>{0.5235987901687622, 3.0});
  CHECK(c.action_low == std::vector<double>{-0.5235987901687622, -3.0});
  REQUIRE(c.obs_scale.size() == 26);
  CHECK(c.obs_scale[0] == 0.16666666666666666);
  CHECK(c.obs_scale[25] == 0.2);
  CHECK(c.iteration_file == "apprfunc_4000.pkl");
  const Tensor& w = run.tensors.at("policy.pi.0.weight");
  CHECK(w.shape == std::vector<int64_t>{64, 26});
  CHECK(w.values.front() == 0.44947394728660583);
  CHECK(w.values.back() == -0.004125273786485195);
  CHECK(run.tensors.at("policy.pi.4.bias").values ==
        std::vector<double>{0.008483906276524067, 0.0025154210161417723});
}

TEST_CASE("GOPS: the highest iteration is read, numerically, and _opt files are skipped") {
  const std::string dir = testing::fixture("gops_run_multi");
  const GopsRun run = read_gops_run(dir);
  CHECK(run.config.iteration_file == "apprfunc_10000.pkl");  // not "500" (string order)
  CHECK(run.tensors.at("policy.pi.K.K").values == std::vector<double>{10000.0});
  testing::check_matches_expected("gops_run_multi/apprfunc/apprfunc_10000.pkl", run.tensors);

  const GopsConfig& c = run.config;
  CHECK(c.policy_func_type == "LipsNet");
  CHECK(c.obs_scale == std::vector<double>{0.5, 0.5, 0.5});  // scalar broadcast
  CHECK(c.obs_shift == std::vector<double>{0.1, 0.2, 0.3});
  CHECK(c.lips_eps == 0.0001);
  CHECK(c.local_lips == false);
  CHECK(c.lips_hidden_sizes == std::vector<int>{4});
  CHECK(c.squash_action == true);
  CHECK(c.hidden_activation == "tanh");
}

TEST_CASE("GOPS: a named apprfunc file is read, _opt included") {
  const std::string dir = testing::fixture("gops_run_multi");
  const GopsRun opt = read_gops_run(dir, "apprfunc_20000_opt.pkl");
  CHECK(opt.config.iteration_file == "apprfunc_20000_opt.pkl");
  CHECK(opt.tensors.at("policy.pi.K.K").values == std::vector<double>{20000.0});
  const GopsRun early = read_gops_run(dir, dir + "/apprfunc/apprfunc_500.pkl");  // a path
  CHECK(early.tensors.at("policy.pi.K.K").values == std::vector<double>{500.0});
  CHECK_THROWS_WITH(read_gops_run(dir, "apprfunc_3.pkl"),
                    Contains("apprfunc/apprfunc_3.pkl: no such apprfunc file"));
}

// A run folder in a scratch dir with `config` as config.json and one good apprfunc file.
struct ScratchRun {
  testing::ScratchDir dir;
  explicit ScratchRun(const std::string& config, bool with_checkpoint = true) {
    testing::write_text(dir.path("config.json"), config);
    if (with_checkpoint) {
      fs::create_directory(dir.path("apprfunc"));
      fs::copy_file(testing::fixture("gops_run_multi/apprfunc/apprfunc_500.pkl"),
                    dir.path("apprfunc/apprfunc_500.pkl"));
    }
  }
};

const char kMinimalConfig[] =
    R"({"obsv_dim": 3, "action_dim": 1, "policy_func_type": "MLP", "policy_func_name": "DetermPolicy")";

std::string config_with(const std::string& extra) {
  return std::string(kMinimalConfig) + (extra.empty() ? "" : ", " + extra) + "}";
}

TEST_CASE("GOPS: a minimal config reads, optional keys stay empty, null means absent") {
  ScratchRun run(config_with(R"("obs_scale": null, "policy_eps": null)"));
  const GopsRun read = read_gops_run(run.dir.path());
  CHECK(read.config.obs_scale.empty());
  CHECK_FALSE(read.config.lips_eps.has_value());
  CHECK(read.config.output_activation == "linear");
  CHECK(read.config.hidden_sizes.empty());
}

TEST_CASE("GOPS: missing files are reported clearly") {
  testing::ScratchDir empty;
  CHECK_THROWS_WITH(read_gops_run(empty.path()), Contains("config.json: missing"));
  ScratchRun no_folder(config_with(""), false);
  CHECK_THROWS_WITH(read_gops_run(no_folder.dir.path()), Contains("apprfunc: missing"));
  ScratchRun no_files(config_with(""), false);
  fs::create_directory(no_files.dir.path("apprfunc"));
  testing::write_text(no_files.dir.path("apprfunc/notes.txt"), "x");
  testing::write_text(no_files.dir.path("apprfunc/apprfunc_7_best.pkl"), "x");
  CHECK_THROWS_WITH(read_gops_run(no_files.dir.path()),
                    Contains("no apprfunc_<iteration>.pkl or apprfunc_<iteration>_opt.pkl files"));
}

TEST_CASE("GOPS: a run with only _opt snapshots reads the highest, numerically, and says so") {
  ScratchRun run(config_with(""), false);
  fs::create_directory(run.dir.path("apprfunc"));
  fs::copy_file(testing::fixture("gops_run_multi/apprfunc/apprfunc_20000_opt.pkl"),
                run.dir.path("apprfunc/apprfunc_20000_opt.pkl"));
  fs::copy_file(testing::fixture("gops_run_multi/apprfunc/apprfunc_10000.pkl"),
                run.dir.path("apprfunc/apprfunc_9000_opt.pkl"));  // "9000" > "20000" as text
  const GopsRun read = read_gops_run(run.dir.path());
  CHECK(read.config.iteration_file == "apprfunc_20000_opt.pkl");
  CHECK(read.tensors.at("policy.pi.K.K").values == std::vector<double>{20000.0});
  CHECK_THAT(read.choice_note, Contains("read apprfunc_20000_opt.pkl, the highest N of 2 "
                                        "best-return snapshot file(s)") &&
                                   Contains("no apprfunc_<N>.pkl"));
  // A broken _opt file is reported by name: it was the one chosen.
  testing::write_text(run.dir.path("apprfunc/apprfunc_30000_opt.pkl"), "not a zip");
  CHECK_THROWS_WITH(read_gops_run(run.dir.path()),
                    Contains("apprfunc_30000_opt.pkl: not a recognised checkpoint"));
}

TEST_CASE("GOPS: with both kinds the plain highest is read and the _opt file is named") {
  const GopsRun run = read_gops_run(testing::fixture("gops_run_multi"));
  CHECK(run.config.iteration_file == "apprfunc_10000.pkl");
  CHECK_THAT(run.choice_note,
             Contains("read apprfunc_10000.pkl, the highest N of 3 apprfunc_<N>.pkl file(s)") &&
                 Contains("apprfunc_20000_opt.pkl is there too: --iteration-file "
                          "apprfunc_20000_opt.pkl exports it"));
  CHECK_THAT(read_gops_run(testing::fixture("gops_run_multi"), "apprfunc_2000.pkl").choice_note,
             Contains("read apprfunc_2000.pkl (named by --iteration-file)"));
}

std::vector<uint8_t> bytes_of(const std::string& text) {
  return std::vector<uint8_t>(text.begin(), text.end());
}

TEST_CASE("GOPS: config nesting is counted outside strings only, up to 32") {
  // Brackets and escaped quotes inside strings are text, not nesting.
  const std::string brackets(40, '[');
  const GopsConfig c =
      parse_gops_config(bytes_of(config_with(R"("env_id": "\")" + brackets + R"(\"{{", "x": )" +
                                             std::string(31, '[') + std::string(31, ']'))),
                        "config.json");
  CHECK(c.obs_dim == 3);
  CHECK_THROWS_WITH(parse_gops_config(bytes_of(config_with(R"("x": )" + std::string(32, '[') +
                                                           std::string(32, ']'))),
                                      "config.json"),
                    Contains("config.json: JSON nests deeper than 32 arrays and objects") &&
                        Contains("the limit is 32"));
}

TEST_CASE("GOPS: obsv_dim and action_dim above 65536 are refused before anything is sized") {
  for (const char* key : {"obsv_dim", "action_dim"}) {
    std::string config = config_with(R"("obs_scale": 1.0)");
    const std::string field = std::string("\"") + key + "\": ";
    const size_t at = config.find(field) + field.size();
    config.replace(at, config.find_first_of(",}", at) - at, "65537");
    CHECK_THROWS_WITH(
        parse_gops_config(bytes_of(config), "config.json"),
        Contains(std::string("key '") + key + "' is 65537") && Contains("the limit is 65536"));
  }
}

TEST_CASE("GOPS: wrong JSON types name the key and the expected type") {
  struct Case {
    std::string config;
    std::string message;
  };
  const Case cases[] = {
      {R"({"action_dim": 1, "policy_func_type": "MLP", "policy_func_name": "D"})",
       "key 'obsv_dim' is missing"},
      {R"({"obsv_dim": "3", "action_dim": 1, "policy_func_type": "MLP", "policy_func_name": "D"})",
       "key 'obsv_dim' must be an integer, got a string"},
      {R"({"obsv_dim": 3.5, "action_dim": 1, "policy_func_type": "MLP", "policy_func_name": "D"})",
       "key 'obsv_dim' must be an integer, got a float"},
      {R"({"obsv_dim": 0, "action_dim": 1, "policy_func_type": "MLP", "policy_func_name": "D"})",
       "key 'obsv_dim' must be positive, got 0"},
      {config_with(R"("policy_hidden_sizes": 64)"),
       "key 'policy_hidden_sizes' must be a list of positive integers, got an integer"},
      {config_with(R"("policy_hidden_sizes": [64, "64"])"),
       "key 'policy_hidden_sizes' must be an integer, got a string"},
      {config_with(R"("action_high_limit": [1, 2])"),
       "key 'action_high_limit' has 2 entries, but action_dim is 1"},
      {config_with(R"("action_low_limit": {"a": 1})"),
       "key 'action_low_limit' must be a list of numbers, got an object"},
      {config_with(R"("obs_scale": [1, 2])"), "key 'obs_scale' has 2 entries, but obsv_dim is 3"},
      {config_with(R"("obs_shift": "zero")"),
       "key 'obs_shift' must be a number or a list of numbers, got a string"},
      {config_with(R"("policy_eps": "1e-4")"), "key 'policy_eps' must be a number, got a string"},
      {config_with(R"("policy_squash_action": 1)"),
       "key 'policy_squash_action' must be true or false, got an integer"},
      {config_with(R"("policy_hidden_activation": ["relu"])"),
       "key 'policy_hidden_activation' must be a string, got a list"},
      {"[1, 2]", "config.json: top level is not a JSON object"},
      {"{\"obsv_dim\": ", "config.json: not valid JSON"},
  };
  for (const Case& c : cases) {
    INFO(c.config);
    ScratchRun run(c.config);
    CHECK_THROWS_WITH(read_gops_run(run.dir.path()), Contains(c.message));
  }
}

TEST_CASE("GOPS: an apprfunc file that is not a torch zip is refused") {
  ScratchRun run(config_with(""), false);
  fs::create_directory(run.dir.path("apprfunc"));
  fs::copy_file(testing::fixture("legacy_format.pt"), run.dir.path("apprfunc/apprfunc_1.pkl"));
  CHECK_THROWS_WITH(read_gops_run(run.dir.path()),
                    Contains("apprfunc_1.pkl: legacy torch.save format"));
  fs::copy_file(testing::fixture("small_ok.safetensors"), run.dir.path("apprfunc/apprfunc_2.pkl"));
  CHECK_THROWS_WITH(read_gops_run(run.dir.path()),
                    Contains("apprfunc_2.pkl: GOPS apprfunc files are torch.save zips"));
}

}  // namespace
}  // namespace flipnet::tools

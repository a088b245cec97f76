#include "tools/export/checkpoint/gops_run.h"

#include <algorithm>
#include <climits>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tools/common/file_bytes.h"
#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/checkpoint_format.h"
#include "tools/export/checkpoint/json_depth.h"
#include "tools/export/checkpoint/torch_checkpoint.h"

namespace flipnet::tools {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Nesting of config.json: GOPS writes 2 (the object, its lists); more is not a GOPS config, and
// its tree would cost far more than its bytes.
constexpr size_t kMaxConfigDepth = 32;

// obsv_dim and action_dim: broadcast settings allocate one double per dimension. A humanoid
// observes 376 values and acts on 17; 65,536 is beyond any vector a control policy reads.
constexpr int kMaxConfigDimension = 65'536;

const char* json_type(const json& value) {
  switch (value.type()) {
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "an integer";
    case json::value_t::number_float:
      return "a float";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "a list";
    case json::value_t::object:
      return "an object";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::null:
      return "null";
    default:
      return "something else";
  }
}

class ConfigReader {
 public:
  ConfigReader(const json& root, std::string path) : root_(root), path_(std::move(path)) {}

  // nullptr if the key is absent or null.
  const json* find(const char* key) const {
    const auto it = root_.find(key);
    return it == root_.end() || it->is_null() ? nullptr : &*it;
  }
  [[noreturn]] void wrong_type(const char* key, const char* expected, const json& got) const {
    throw ToolError(path_ + ": key '" + key + "' must be " + expected + ", got " + json_type(got));
  }
  [[noreturn]] void fail(const char* key, const std::string& message) const {
    throw ToolError(path_ + ": key '" + key + "' " + message);
  }
  const json& require(const char* key) const {
    const json* value = find(key);
    if (value == nullptr) throw ToolError(path_ + ": key '" + key + "' is missing");
    return *value;
  }

  int integer(const char* key, const json& value) const {
    if (!value.is_number_integer()) wrong_type(key, "an integer", value);
    if (value.is_number_unsigned() && value.get<uint64_t>() > INT_MAX) fail(key, "is too large");
    const int64_t v = value.get<int64_t>();
    if (v < INT_MIN || v > INT_MAX) fail(key, "is out of range");
    return static_cast<int>(v);
  }
  int positive_int(const char* key) const {
    const int v = integer(key, require(key));
    if (v <= 0) fail(key, "must be positive, got " + std::to_string(v));
    return v;
  }
  int dimension(const char* key) const {
    const int v = positive_int(key);
    if (v > kMaxConfigDimension)
      fail(key, "is " + std::to_string(v) +
                    ", more than a policy's inputs or outputs can be; the "
                    "limit is " +
                    std::to_string(kMaxConfigDimension));
    return v;
  }
  double number(const char* key, const json& value) const {
    if (!value.is_number()) wrong_type(key, "a number", value);
    return value.get<double>();
  }
  std::string string(const char* key, const json& value) const {
    if (!value.is_string()) wrong_type(key, "a string", value);
    return value.get<std::string>();
  }
  std::vector<double> numbers(const char* key) const {
    const json* value = find(key);
    if (value == nullptr) return {};
    if (!value->is_array()) wrong_type(key, "a list of numbers", *value);
    std::vector<double> out;
    for (const json& item : *value) {
      if (!item.is_number()) wrong_type(key, "a list of numbers", item);
      out.push_back(item.get<double>());
    }
    return out;
  }
  std::vector<int> sizes(const char* key) const {
    const json* value = find(key);
    if (value == nullptr) return {};
    if (!value->is_array()) wrong_type(key, "a list of positive integers", *value);
    std::vector<int> out;
    for (const json& item : *value) {
      const int v = integer(key, item);
      if (v <= 0) fail(key, "must hold positive integers, got " + std::to_string(v));
      out.push_back(v);
    }
    return out;
  }
  // A number applies to every observation; a list must have one entry per observation.
  std::vector<double> per_observation(const char* key, int obs_dim) const {
    const json* value = find(key);
    if (value == nullptr) return {};
    if (value->is_number())
      return std::vector<double>(static_cast<size_t>(obs_dim), value->get<double>());
    if (!value->is_array()) wrong_type(key, "a number or a list of numbers", *value);
    std::vector<double> out = numbers(key);
    if (out.size() != static_cast<size_t>(obs_dim)) {
      fail(key, "has " + std::to_string(out.size()) + " entries, but obsv_dim is " +
                    std::to_string(obs_dim));
    }
    return out;
  }
  std::vector<double> per_action(const char* key, int action_dim) const {
    std::vector<double> out = numbers(key);
    if (!out.empty() && out.size() != static_cast<size_t>(action_dim)) {
      fail(key, "has " + std::to_string(out.size()) + " entries, but action_dim is " +
                    std::to_string(action_dim));
    }
    return out;
  }
  std::optional<bool> boolean(const char* key) const {
    const json* value = find(key);
    if (value == nullptr) return std::nullopt;
    if (!value->is_boolean()) wrong_type(key, "true or false", *value);
    return value->get<bool>();
  }

 private:
  const json& root_;
  std::string path_;
};

// "apprfunc_1200.pkl" -> "1200" (with `tail` "_opt.pkl": "apprfunc_1200_opt.pkl" -> "1200");
// empty unless the name is exactly that pattern.
std::string iteration_digits(const std::string& name, const std::string& tail) {
  const std::string head = "apprfunc_";
  if (name.size() <= head.size() + tail.size() || name.compare(0, head.size(), head) != 0 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0) {
    return "";
  }
  std::string digits = name.substr(head.size(), name.size() - head.size() - tail.size());
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return "";
  }
  return digits;
}

// Compares decimal strings of any length numerically.
bool less_iteration(std::string a, std::string b) {
  a.erase(0, std::min(a.find_first_not_of('0'), a.size()));
  b.erase(0, std::min(b.find_first_not_of('0'), b.size()));
  return a.size() != b.size() ? a.size() < b.size() : a < b;
}

// The file of one kind (apprfunc_<N>.pkl or apprfunc_<N>_opt.pkl) with the highest N, and how
// many of that kind there are.
struct Highest {
  std::string name, digits;
  int count = 0;
};

}  // namespace

GopsConfig read_gops_config(const std::string& config_path) {
  std::error_code ec;
  if (!fs::is_regular_file(config_path, ec)) {
    throw ToolError(config_path +
                    ": missing; a GOPS run folder holds config.json next to "
                    "apprfunc/");
  }
  return parse_gops_config(read_file_bytes(config_path, kJsonConfigFile), config_path);
}

GopsConfig parse_gops_config(const std::vector<uint8_t>& bytes, const std::string& config_path) {
  check_json_depth(bytes, kMaxConfigDepth, config_path);
  json root;
  try {
    root = json::parse(bytes.begin(), bytes.end());
  } catch (const json::exception& e) {
    throw ToolError(config_path + ": not valid JSON: " + e.what());
  }
  if (!root.is_object()) throw ToolError(config_path + ": top level is not a JSON object");
  const ConfigReader in(root, config_path);

  GopsConfig config;
  config.obs_dim = in.dimension("obsv_dim");
  config.action_dim = in.dimension("action_dim");
  config.action_high = in.per_action("action_high_limit", config.action_dim);
  config.action_low = in.per_action("action_low_limit", config.action_dim);
  config.policy_func_type = in.string("policy_func_type", in.require("policy_func_type"));
  config.policy_func_name = in.string("policy_func_name", in.require("policy_func_name"));
  config.hidden_sizes = in.sizes("policy_hidden_sizes");
  if (const json* v = in.find("policy_hidden_activation")) {
    config.hidden_activation = in.string("policy_hidden_activation", *v);
  }
  if (const json* v = in.find("policy_output_activation")) {
    config.output_activation = in.string("policy_output_activation", *v);
  }
  config.obs_scale = in.per_observation("obs_scale", config.obs_dim);
  config.obs_shift = in.per_observation("obs_shift", config.obs_dim);
  if (const json* v = in.find("policy_eps")) config.lips_eps = in.number("policy_eps", *v);
  config.local_lips = in.boolean("policy_local_lips");
  config.lips_hidden_sizes = in.sizes("policy_lips_hidden_sizes");
  config.squash_action = in.boolean("policy_squash_action");
  if (const json* v = in.find("policy_act_distribution"))
    config.act_distribution = in.string("policy_act_distribution", *v);
  if (const json* v = in.find("policy_std_type"))
    config.std_type = in.string("policy_std_type", *v);
  return config;
}

GopsCheckpointChoice select_gops_checkpoint(const std::string& run_dir,
                                            const std::string& iteration_file) {
  const fs::path folder = fs::path(run_dir) / "apprfunc";
  std::error_code ec;
  if (!iteration_file.empty()) {
    const fs::path inside = folder / iteration_file;
    if (iteration_file.find('/') == std::string::npos && fs::is_regular_file(inside, ec)) {
      return {inside.string(), "read " + iteration_file + " (named by --iteration-file)"};
    }
    if (fs::is_regular_file(iteration_file, ec))
      return {iteration_file, "read " + iteration_file + " (named by --iteration-file)"};
    throw ToolError(inside.string() +
                    ": no such apprfunc file (named as the GOPS iteration "
                    "file)");
  }
  if (!fs::is_directory(folder, ec)) {
    throw ToolError(folder.string() +
                    ": missing; a GOPS run folder holds apprfunc/ with "
                    "apprfunc_<iteration>.pkl files");
  }
  Highest plain, opt;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file(ec)) continue;
    for (auto [kind, tail] : {std::pair{&plain, ".pkl"}, std::pair{&opt, "_opt.pkl"}}) {
      const std::string digits = iteration_digits(name, tail);
      if (digits.empty()) continue;
      ++kind->count;
      if (kind->name.empty() || less_iteration(kind->digits, digits)) {
        kind->name = name;
        kind->digits = digits;
      }
    }
  }
  if (ec) throw ToolError(folder.string() + ": cannot list: " + ec.message());
  if (plain.name.empty() && opt.name.empty()) {
    throw ToolError(folder.string() +
                    ": no apprfunc_<iteration>.pkl or apprfunc_<iteration>_opt.pkl files");
  }
  if (plain.name.empty()) {
    return {(folder / opt.name).string(),
            "read " + opt.name + ", the highest N of " + std::to_string(opt.count) +
                " best-return snapshot file(s) apprfunc_<N>_opt.pkl (the run has no "
                "apprfunc_<N>.pkl)"};
  }
  std::string note = "read " + plain.name + ", the highest N of " + std::to_string(plain.count) +
                     " apprfunc_<N>.pkl file(s)";
  if (!opt.name.empty())
    note += "; the best-return snapshot " + opt.name + " is there too: --iteration-file " +
            opt.name + " exports it";
  return {(folder / plain.name).string(), note};
}

GopsRun read_gops_run(const std::string& run_dir, const std::string& iteration_file) {
  GopsRun run;
  run.config = read_gops_config((fs::path(run_dir) / "config.json").string());
  const GopsCheckpointChoice choice = select_gops_checkpoint(run_dir, iteration_file);
  run.checkpoint_path = choice.path;
  run.choice_note = choice.note;
  run.config.iteration_file = fs::path(run.checkpoint_path).filename().string();
  run.checkpoint_bytes = read_file_bytes(run.checkpoint_path, kCheckpointFile);
  const CheckpointFormat format = detect_checkpoint_format(run.checkpoint_bytes);
  refuse_unreadable_format(format, run.checkpoint_bytes, run.checkpoint_path);
  if (format != CheckpointFormat::kTorchZip) {
    throw ToolError(run.checkpoint_path +
                    ": GOPS apprfunc files are torch.save zips; this one "
                    "is not");
  }
  run.tensors = read_torch_zip(run.checkpoint_bytes, run.checkpoint_path);
  return run;
}

}  // namespace flipnet::tools

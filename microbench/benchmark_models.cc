#include "microbench/benchmark_models.h"

#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "tools/common/tool_error.h"
#include "tools/export/blob_writer.h"
#include "tools/export/self_test.h"

namespace flipnet::microbench {
namespace {

// nn.Linear's default init: weight and bias uniform in +-1/sqrt(inputs).
tools::DenseSpec linear(uint32_t inputs, uint32_t outputs, blob::Activation activation,
                        std::mt19937& rng) {
  const double bound = 1.0 / std::sqrt(static_cast<double>(inputs));
  std::uniform_real_distribution<double> uniform(-bound, bound);
  tools::DenseSpec layer;
  layer.inputs = inputs;
  layer.outputs = outputs;
  layer.activation = activation;
  layer.weight.resize(size_t{inputs} * outputs);
  layer.bias.resize(outputs);
  for (double& w : layer.weight) w = uniform(rng);
  for (double& b : layer.bias) b = uniform(rng);
  layer.source = "benchmark";
  return layer;
}

std::vector<tools::DenseSpec> chain(uint32_t inputs, const std::vector<uint32_t>& hidden,
                                    uint32_t outputs, blob::Activation hidden_activation,
                                    blob::Activation output_activation, std::mt19937& rng) {
  std::vector<tools::DenseSpec> layers;
  uint32_t width = inputs;
  for (uint32_t h : hidden) {
    layers.push_back(linear(width, h, hidden_activation, rng));
    width = h;
  }
  layers.push_back(linear(width, outputs, output_activation, rng));
  return layers;
}

std::vector<double> read_csv(const std::string& path, std::string* error) {
  std::ifstream in(path);
  if (!in) *error = path + ": cannot read";
  std::vector<double> values;
  std::string line, field;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    while (std::getline(fields, field, ',')) values.push_back(std::stod(field));
  }
  return values;
}

void replay_recorded(RecordedModel* r, const std::string& folder, const std::string& name) {
  char message[512];
  const std::string blob = folder + name + ".flip";
  if (!r->loaded.load(blob.c_str(), /*self_test=*/true, message, sizeof message)) {
    r->error = message;
    return;
  }
  const Model& m = r->loaded.model();
  const std::vector<double> obs = read_csv(folder + name + "-observations.csv", &r->error);
  const std::vector<double> expected = read_csv(folder + name + "-expected-actions.csv", &r->error);
  r->steps = static_cast<uint32_t>(obs.size() / m.obs_dim);
  if (!r->error.empty()) return;
  if (r->steps == 0 || obs.size() != size_t{r->steps} * m.obs_dim ||
      expected.size() != size_t{r->steps} * m.action_dim) {
    r->error = name + ": observation and action CSVs do not match the model's shape";
    return;
  }
  r->observations.assign(obs.begin(), obs.end());
  std::vector<float> action(m.action_dim);
  Policy& policy = r->loaded.policy();
  policy.reset();
  for (uint32_t t = 0; t < r->steps; ++t) {
    const float* o = r->observations.data() + size_t{t} * m.obs_dim;
    if (!policy.step({o, m.obs_dim}, {action.data(), action.size()}).ok()) {
      r->error = name + ": a recorded step failed";
      return;
    }
    for (uint32_t i = 0; i < m.action_dim; ++i) {
      const double e = expected[size_t{t} * m.action_dim + i];
      r->worst_error =
          std::fmax(r->worst_error, std::fabs(action[i] - e) / std::fmax(1.0, std::fabs(e)));
    }
  }
  policy.reset();
  if (!(r->worst_error <= 1e-4))
    r->error = name + ": actions differ from PyTorch's by " + std::to_string(r->worst_error);
}

}  // namespace

tools::ModelSpec flipnet_spec(const FlipNetShape& shape, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  tools::ModelSpec s;
  s.architecture = blob::Architecture::kFlipNet;
  s.source_architecture = blob::SourceArchitecture::kFlipNet;
  s.obs_dim = shape.obs_dim;
  s.obs_len = shape.obs_len;
  s.action_dim = shape.action_dim;
  s.filter = shape.filter;
  const bool two_d = shape.filter == blob::FilterKind::kSpectral2d;
  s.kernel_rows = two_d ? shape.obs_len : shape.obs_len / 2 + 1;
  s.kernel_cols = two_d ? shape.obs_dim / 2 + 1 : shape.obs_dim;
  s.kernel.resize(size_t{s.kernel_rows} * s.kernel_cols);
  for (auto& k : s.kernel) k = {1.0 + 0.1 * normal(rng), 0.1 * normal(rng)};
  s.window_order = blob::WindowOrder::kNewestFirst;
  s.window_pad = blob::WindowPad::kFirst;
  s.policy = chain(shape.obs_dim, shape.hidden, shape.action_dim, blob::Activation::kGelu,
                   blob::Activation::kTanh, rng);
  s.source.path = "microbench (random weights)";
  return s;
}

tools::ModelSpec lipsnet_spec(uint32_t obs_dim, const std::vector<uint32_t>& hidden,
                              uint32_t action_dim, blob::LipschitzK k, uint32_t seed) {
  std::mt19937 rng(seed);
  tools::ModelSpec s;
  s.architecture = blob::Architecture::kLipsNet;
  s.source_architecture = blob::SourceArchitecture::kLipsNet;
  s.obs_dim = obs_dim;
  s.action_dim = action_dim;
  s.policy =
      chain(obs_dim, hidden, action_dim, blob::Activation::kGelu, blob::Activation::kIdentity, rng);
  s.lipschitz_k = k;
  if (k == blob::LipschitzK::kGlobal) s.k_parameter = 1.5;
  if (k == blob::LipschitzK::kLocal)
    s.k_net =
        chain(obs_dim, {64, 64}, 1, blob::Activation::kTanh, blob::Activation::kSoftplus, rng);
  s.lips_eps = 1e-4;
  s.output_map = blob::OutputMap::kTanh;
  s.source.path = "microbench (random weights)";
  return s;
}

tools::ModelSpec single_layer_spec(uint32_t inputs, uint32_t outputs, uint32_t seed) {
  std::mt19937 rng(seed);
  tools::ModelSpec s;
  s.obs_dim = inputs;
  s.action_dim = outputs;
  s.policy.push_back(linear(inputs, outputs, blob::Activation::kIdentity, rng));
  s.source.path = "microbench (random weights)";
  return s;
}

BuiltModel& built_model(const std::string& key, const std::function<tools::ModelSpec()>& make) {
  static std::map<std::string, std::unique_ptr<BuiltModel>> cache;
  std::unique_ptr<BuiltModel>& slot = cache[key];
  if (slot) return *slot;
  slot = std::make_unique<BuiltModel>();
  BuiltModel& b = *slot;
  b.spec = make();
  try {
    b.blob = std::make_unique<tools::AlignedBytes>(
        tools::write_blob(b.spec, tools::make_self_test(b.spec)));
  } catch (const tools::ToolError& e) {
    b.error = key + ": export failed: " + e.what();
    return b;
  }
  float worst = 0.0f;
  if (!b.opened.open(b.blob->span()))
    b.error = key + ": the runtime refused the blob";
  else if (!b.opened.policy().run_self_test(&worst).ok())
    b.error =
        key + ": self-test against the double reference failed, worst " + std::to_string(worst);
  return b;
}

RecordedModel& recorded_model(const std::string& name) {
  static std::map<std::string, std::unique_ptr<RecordedModel>> cache;
  std::unique_ptr<RecordedModel>& slot = cache[name];
  if (!slot) {
    slot = std::make_unique<RecordedModel>();
    replay_recorded(slot.get(), std::string(FLIPNET_SOURCE_DIR) + "/models/benchmark/", name);
  }
  return *slot;
}

std::vector<float> random_rows(uint32_t rows, uint32_t cols, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::vector<float> values(size_t{rows} * cols);
  for (float& v : values) v = normal(rng);
  return values;
}

}  // namespace flipnet::microbench

#include "tests/support/test_models.h"

#include <cstring>

namespace flipnet::tools::testing {

double Rng::uniform(double lo, double hi) {
  uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return lo + (hi - lo) * static_cast<double>(z >> 11) / 9007199254740992.0;
}

Tensor random_tensor(const std::vector<int64_t>& shape, Rng& rng, double scale) {
  Tensor t;
  t.shape = shape;
  t.source_dtype = "float32";
  for (int64_t i = 0; i < t.numel(); ++i) t.values.push_back(rng.weight(scale));
  return t;
}

Tensor constant_tensor(const std::vector<int64_t>& shape, double value) {
  Tensor t;
  t.shape = shape;
  t.source_dtype = "float32";
  t.values.assign(static_cast<size_t>(t.numel()), value);
  return t;
}

void add_linear_chain(TensorMap* map, const std::string& prefix, const std::vector<int>& sizes,
                      Rng& rng, double scale) {
  for (size_t j = 0; j + 1 < sizes.size(); ++j) {
    const std::string base = prefix + std::to_string(2 * j);
    (*map)[base + ".weight"] = random_tensor({sizes[j + 1], sizes[j]}, rng, scale);
    (*map)[base + ".bias"] = random_tensor({sizes[j + 1]}, rng, 0.1);
  }
}

TensorMap flipnet_tensors(uint32_t obs_len, uint32_t obs_dim, const std::vector<int>& hidden,
                          uint32_t action_dim, bool fft_2d, TestNorm norm, Rng& rng,
                          const std::string& prefix) {
  TensorMap m;
  const int64_t rows = fft_2d ? obs_len : obs_len / 2 + 1;
  const int64_t cols = fft_2d ? obs_dim / 2 + 1 : obs_dim;
  Tensor k;
  k.shape = {rows, cols, 2};
  k.source_dtype = "float32";
  for (int64_t i = 0; i < rows * cols; ++i) {
    k.values.push_back(static_cast<float>(1.0 + rng.uniform(-0.5, 0.5)));
    k.values.push_back(static_cast<float>(rng.uniform(-0.3, 0.3)));
  }
  m[prefix + "filter_kernel"] = k;
  std::vector<int> sizes{static_cast<int>(obs_dim)};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(static_cast<int>(action_dim));
  add_linear_chain(&m, prefix + "mlp.", sizes, rng);
  const int64_t d = obs_dim;
  if (norm != TestNorm::kNone) {
    Tensor w = random_tensor({d}, rng, 0.3);
    for (double& v : w.values) v += 1.0;
    m[prefix + "norm_layer.weight"] = w;
    m[prefix + "norm_layer.bias"] = random_tensor({d}, rng, 0.2);
  }
  if (norm == TestNorm::kBatch) {
    m[prefix + "norm_layer.running_mean"] = random_tensor({d}, rng, 0.5);
    Tensor var = random_tensor({d}, rng, 0.4);
    for (double& v : var.values) v = static_cast<float>(v + 1.0);
    m[prefix + "norm_layer.running_var"] = var;
    Tensor n;
    n.source_dtype = "int64";
    n.values = {1234};
    m[prefix + "norm_layer.num_batches_tracked"] = n;
  }
  return m;
}

TensorMap lipsnet_tensors(uint32_t obs_dim, const std::vector<int>& hidden, uint32_t action_dim,
                          bool local_k, const std::vector<int>& k_hidden, bool gops, Rng& rng,
                          const std::string& prefix) {
  TensorMap m;
  std::vector<int> sizes{static_cast<int>(obs_dim)};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(static_cast<int>(action_dim));
  add_linear_chain(&m, prefix + (gops ? "pi.mlp." : "f_net."), sizes, rng);
  const std::string k = prefix + (gops ? "pi.K.K" : "k_net.k");
  if (local_k) {
    std::vector<int> ks{static_cast<int>(obs_dim)};
    ks.insert(ks.end(), k_hidden.begin(), k_hidden.end());
    ks.push_back(1);
    add_linear_chain(&m, k + ".", ks, rng);
  } else {
    Tensor t;
    t.source_dtype = "float32";
    t.values = {static_cast<float>(rng.uniform(0.5, 3.0))};
    m[k] = t;  // 0-dim
  }
  if (gops) {
    m[prefix + "act_high_lim"] = constant_tensor({action_dim}, 2.0);
    m[prefix + "act_low_lim"] = constant_tensor({action_dim}, -1.0);
  }
  return m;
}

TensorMap gops_mlp_tensors(uint32_t obs_dim, const std::vector<int>& hidden, uint32_t action_dim,
                           Rng& rng, const std::string& prefix) {
  TensorMap m;
  std::vector<int> sizes{static_cast<int>(obs_dim)};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(static_cast<int>(action_dim));
  add_linear_chain(&m, prefix + "pi.", sizes, rng);
  m[prefix + "act_high_lim"] = constant_tensor({action_dim}, 2.0);
  m[prefix + "act_low_lim"] = constant_tensor({action_dim}, -2.0);
  return m;
}

CheckpointSource source_of(TensorMap tensors, const std::string& format) {
  CheckpointSource s;
  s.path = "in-memory." + format;
  s.format = format;
  s.sha256 = std::string(64, '0');
  s.tensors = std::move(tensors);
  return s;
}

GopsConfig gops_config(const std::string& func_type, uint32_t obs_dim,
                       const std::vector<int>& hidden, uint32_t action_dim) {
  GopsConfig c;
  c.obs_dim = static_cast<int>(obs_dim);
  c.action_dim = static_cast<int>(action_dim);
  c.policy_func_type = func_type;
  c.policy_func_name = "DetermPolicy";
  c.hidden_sizes = hidden;
  c.hidden_activation = "relu";
  c.output_activation = "linear";
  c.iteration_file = "apprfunc_100.pkl";
  return c;
}

std::vector<uint8_t> safetensors_bytes(const TensorMap& tensors) {
  std::string header = "{";
  std::vector<uint8_t> data;
  for (const auto& [name, t] : tensors) {
    const bool integer = t.source_dtype == "int64";
    const size_t begin = data.size();
    for (double v : t.values) {
      uint8_t bytes[8];
      if (integer) {
        const int64_t i = static_cast<int64_t>(v);
        std::memcpy(bytes, &i, 8);
        data.insert(data.end(), bytes, bytes + 8);
      } else {
        const float f = static_cast<float>(v);
        std::memcpy(bytes, &f, 4);
        data.insert(data.end(), bytes, bytes + 4);
      }
    }
    std::string shape;
    for (size_t i = 0; i < t.shape.size(); ++i)
      shape += (i ? "," : "") + std::to_string(t.shape[i]);
    if (header.size() > 1) header += ",";
    header += "\"" + name + "\":{\"dtype\":\"" + (integer ? "I64" : "F32") + "\",\"shape\":[" +
              shape + "],\"data_offsets\":[" + std::to_string(begin) + "," +
              std::to_string(data.size()) + "]}";
  }
  header += "}";
  while (header.size() % 8 != 0) header += ' ';
  const uint64_t n = header.size();
  std::vector<uint8_t> out(8 + header.size() + data.size());
  std::memcpy(out.data(), &n, 8);
  std::memcpy(out.data() + 8, header.data(), header.size());
  if (!data.empty()) std::memcpy(out.data() + 8 + header.size(), data.data(), data.size());
  return out;
}

}  // namespace flipnet::tools::testing

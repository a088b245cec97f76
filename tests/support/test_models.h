// In-memory checkpoints for the exporter tests: the key layouts of FlipNet.py, lipsnet.py and
// GOPS, filled with deterministic pseudo-random weights.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tools/export/checkpoint/checkpoint_reader.h"
#include "tools/export/checkpoint/tensor.h"

namespace flipnet::tools::testing {

class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  double uniform(double lo, double hi);  // [lo, hi)
  // Rounded to float32, as a checkpoint holds.
  double weight(double scale) {
    return static_cast<double>(static_cast<float>(uniform(-scale, scale)));
  }

 private:
  uint64_t state_;
};

Tensor random_tensor(const std::vector<int64_t>& shape, Rng& rng, double scale = 0.5);
Tensor constant_tensor(const std::vector<int64_t>& shape, double value);

// prefix + "{2j}.weight" (sizes[j+1], sizes[j]) and ".bias".
void add_linear_chain(TensorMap* map, const std::string& prefix, const std::vector<int>& sizes,
                      Rng& rng, double scale = 0.5);

enum class TestNorm { kNone, kLayer, kBatch };

// FlipNet.py: filter_kernel 2-D (L, D//2+1, 2) or 1-D (L//2+1, D, 2) near 1 + 0i as trained, mlp
// sizes [D, hidden..., action_dim], optional norm_layer.*.
TensorMap flipnet_tensors(uint32_t obs_len, uint32_t obs_dim, const std::vector<int>& hidden,
                          uint32_t action_dim, bool fft_2d, TestNorm norm, Rng& rng,
                          const std::string& prefix = "");

// lipsnet.py (f_net/k_net) or GOPS (pi.mlp/pi.K.K, with act_high_lim/act_low_lim).
TensorMap lipsnet_tensors(uint32_t obs_dim, const std::vector<int>& hidden, uint32_t action_dim,
                          bool local_k, const std::vector<int>& k_hidden, bool gops, Rng& rng,
                          const std::string& prefix = "");

// GOPS DetermPolicy: prefix + "pi.{2j}.*" and act_high_lim/act_low_lim (+-2).
TensorMap gops_mlp_tensors(uint32_t obs_dim, const std::vector<int>& hidden, uint32_t action_dim,
                           Rng& rng, const std::string& prefix = "policy.");

CheckpointSource source_of(TensorMap tensors, const std::string& format = "safetensors");

// A GOPS config.json as read_gops_config returns it, matching gops_mlp_tensors.
GopsConfig gops_config(const std::string& func_type, uint32_t obs_dim,
                       const std::vector<int>& hidden, uint32_t action_dim);

// Safetensors bytes (F32 for float tensors, I64 for int64) of a TensorMap, for CLI fixtures.
std::vector<uint8_t> safetensors_bytes(const TensorMap& tensors);

}  // namespace flipnet::tools::testing

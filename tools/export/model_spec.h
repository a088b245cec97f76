// The exporter's in-memory model, in double, as the checkpoint describes it: the FlipNet kernel K
// as trained, the norm as trained (LayerNorm weights or BatchNorm running statistics), the global
// LipsNet k before softplus. Derived forms (G, taps, folded BatchNorm, softplus(k)) are computed
// from it by the blob planner; the reference policy works from these original forms, so the
// self-test checks the derivations too. Spectral norm is folded when the spec is built
// (spectral_norm.h): its weight is what PyTorch's eval uses.
#pragma once

#include <complex>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/blob_format.h"

namespace flipnet::tools {

struct DenseSpec {
  uint32_t inputs = 0;
  uint32_t outputs = 0;
  std::vector<double> weight;  // outputs x inputs, row-major (PyTorch Linear.weight)
  std::vector<double> bias;    // outputs
  blob::Activation activation = blob::Activation::kIdentity;
  std::string source;  // checkpoint key prefix, e.g. "policy.pi.2", for messages
};

enum class NormSpec { kNone, kLayerNorm, kBatchNorm };

struct SourceInfo {
  std::string path;             // as given on the command line
  std::string format;           // "torch-zip", "safetensors", "gops-run"
  std::string sha256;           // of the checkpoint file
  std::string prefix;           // key prefix of the policy, e.g. "policy."
  std::string layout;           // what the keys looked like, e.g. "GOPS DetermPolicy (pi.{2j})"
  std::string iteration_file;   // GOPS runs: the apprfunc file used
  std::string entry;            // inside the file: "key 'model'", "whole module (...)", or ""
  std::string stochastic_head;  // how a Gaussian head was exported, or ""
  std::string flags;            // describe_flags()
};

struct ModelSpec {
  blob::Architecture architecture = blob::Architecture::kMlp;
  blob::SourceArchitecture source_architecture = blob::SourceArchitecture::kMlp;
  uint32_t obs_dim = 0;
  uint32_t obs_len = 1;  // FlipNet window rows; 1 otherwise
  uint32_t action_dim = 0;

  // Network input = (observation + shift) * scale; empty = 0 shift / unit scale.
  std::vector<double> input_scale;
  std::vector<double> input_shift;

  // FlipNet.
  blob::FilterKind filter = blob::FilterKind::kNone;
  // filter_kernel as complex: 2-D (obs_len, obs_dim/2+1), 1-D (obs_len/2+1, obs_dim), row-major.
  std::vector<std::complex<double>> kernel;
  uint32_t kernel_rows = 0;
  uint32_t kernel_cols = 0;
  NormSpec norm = NormSpec::kNone;
  std::vector<double> norm_weight;  // obs_dim (LayerNorm/BatchNorm affine weight)
  std::vector<double> norm_bias;
  std::vector<double> norm_running_mean;  // BatchNorm only
  std::vector<double> norm_running_var;
  double norm_eps = 1e-5;  // PyTorch default, not stored in checkpoints
  blob::WindowOrder window_order = blob::WindowOrder::kOldestFirst;
  blob::WindowPad window_pad = blob::WindowPad::kZeros;

  // The MLP (FlipNet head, LipsNet f), in evaluation order.
  std::vector<DenseSpec> policy;

  // LipsNet.
  blob::LipschitzK lipschitz_k = blob::LipschitzK::kNone;
  double k_parameter = 0.0;      // global K = softplus(k_parameter)
  std::vector<DenseSpec> k_net;  // local K network, obs_dim -> 1
  double lips_eps = 0.0;

  // Stochastic actors: the action distribution whose mode() is the action ("" if unknown).
  std::string stochastic_distribution;

  blob::OutputMap output_map = blob::OutputMap::kNone;
  std::vector<double> action_low;  // action_dim, with kLimits
  std::vector<double> action_high;

  SourceInfo source;
};

}  // namespace flipnet::tools

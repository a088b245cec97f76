// A plain double-precision streaming implementation of docs/policy-semantics.md, independent of
// the runtime: it keeps every network input since reset, builds the whole window each step,
// runs the norm as trained (not folded), the FULL 2-D rfft2/irfft2 (or 1-D rfft/irfft) with
// norm='ortho' (double FFTs, ortho_transforms.h) on the trained kernel K (not G or taps), the MLP,
// LipsNet's Jacobian by forward-mode products, and the output map. It gives the blob's self-test
// vector and is what the tests check the exporter's derived tensors against.
#pragma once

#include <vector>

#include "tools/export/model_spec.h"

namespace flipnet::tools {

class ReferencePolicy {
 public:
  explicit ReferencePolicy(const ModelSpec& spec) : spec_(&spec) {}

  void reset() { inputs_.clear(); }
  // Takes an observation into the history without computing its action: the network has no
  // state besides the window, so the actions of later steps are the same.
  void observe(const std::vector<double>& observation);
  // Raw observation (obs_dim values) -> action (action_dim values).
  std::vector<double> step(const std::vector<double>& observation);
  // The window (obs_len x obs_dim, row-major, before the norm) of the last step; with
  // short-history padding only the rows received, min(steps, obs_len) of them.
  std::vector<double> window() const;
  // The network output before the output map, of the last step.
  const std::vector<double>& last_head_output() const { return head_; }

 private:
  const ModelSpec* spec_;
  std::vector<std::vector<double>> inputs_;  // network inputs since reset, oldest first
  std::vector<double> head_;
};

// The stages, for tests.
std::vector<double> reference_network_input(const ModelSpec& spec,
                                            const std::vector<double>& observation);
// Norm of each row, then row 0 of the full inverse transform (obs_dim values). A window of fewer
// than obs_len rows is zero-filled after the norm, as FlipNet.py's rfft2(x, s=(L, D)) does.
std::vector<double> reference_filter(const ModelSpec& spec, const std::vector<double>& window);

struct MlpResult {
  std::vector<double> output;
  std::vector<double> jacobian;  // outputs x inputs, row-major (empty unless asked for)
};
MlpResult reference_mlp(const std::vector<DenseSpec>& layers, const std::vector<double>& x,
                        bool with_jacobian);

// MLP, or LipsNet's K f / (||J_f||_F + eps), on the features the network's head sees.
std::vector<double> reference_head(const ModelSpec& spec, const std::vector<double>& features);
std::vector<double> reference_output_map(const ModelSpec& spec, std::vector<double> y);

}  // namespace flipnet::tools

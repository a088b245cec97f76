// Which network a state dict holds, and under which key prefix, from the key names alone:
//   FlipNet           P.filter_kernel + P.mlp.{2j}.weight [+ P.norm_layer.*]
//   LipsNet (public)  P.f_net.{2j}.* + P.k_net.k (global) or P.k_net.k.{2j}.* (local)
//   LipsNet (GOPS)    P.pi.mlp.{2j}.* + P.pi.K.K or P.pi.K.K.{2j}.* [+ P.act_high_lim/act_low_lim]
//   MLP (GOPS)        P.pi.{2j}.* [+ P.act_high_lim/act_low_lim]   (DetermPolicy)
//   Gaussian policy   P.mean.{2j}.* + P.log_std.{2j}.* or P.log_std, or P.policy.{2j}.* with
//                     P.act_high_lim/act_low_lim (GOPS StochaPolicy; the mean is exported)
//   MLP               P.{2j}.*
// (any Linear may be spectrally normalized: weight_orig/weight_u/weight_v). A layout that is part
// of a bigger one (FlipNet's mlp.* as a plain MLP) is dropped; GOPS networks other than the
// policy (policy_target.*, q*, v*, value*, *_target.*, log_alpha) are skipped unless --prefix
// names them.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tools/export/checkpoint/tensor.h"
#include "tools/export/export_options.h"

namespace flipnet::tools {

enum class LayoutKind { kFlipNet, kLipsNet, kGopsLipsNet, kGopsMlp, kStochastic, kMlp };

struct KeyLayout {
  LayoutKind kind = LayoutKind::kMlp;
  std::string prefix;
  std::set<std::string> keys;  // every key the layout uses
  bool spectral_norm = false;  // some Linear has weight_orig (or a parametrization)
  // kStochastic (GOPS StochaPolicy's std_type): "mlp_shared" (P.policy.{2j}, 2 * action_dim
  // outputs, mean first), "mlp_separated" (P.mean.{2j} + P.log_std.{2j}), "parameter"
  // (P.mean.{2j} + the tensor P.log_std).
  std::string head;
};

// All candidates after pruning and skipping (before --arch), in a fixed order.
std::vector<KeyLayout> find_key_layouts(const TensorMap& tensors,
                                        const std::optional<std::string>& prefix);

// The one layout matching --prefix/--arch; throws ToolError naming the candidates otherwise.
KeyLayout select_key_layout(const TensorMap& tensors, const std::optional<ArchFlag>& arch,
                            const std::optional<std::string>& prefix);

// A network name that belongs to training, not to the policy: policy_target, *_target, q, q1..,
// v, value*, log_alpha, critic*. Applies to key prefixes and to wrapper-dict keys alike.
bool is_training_network_name(const std::string& name);

ArchFlag layout_arch(const KeyLayout& layout);
std::string describe_layout(const KeyLayout& layout);  // "FlipNet at prefix 'policy.'"
const char* layout_kind_name(LayoutKind kind);         // "GOPS DetermPolicy (pi.{2j})"

}  // namespace flipnet::tools

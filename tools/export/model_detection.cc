#include "tools/export/model_detection.h"

#include <algorithm>
#include <cmath>

#include "tools/common/tool_error.h"
#include "tools/export/activation_names.h"
#include "tools/export/dense_chain.h"
#include "tools/export/flipnet_filter.h"
#include "tools/export/gops_settings.h"
#include "tools/export/key_layout.h"
#include "tools/export/model_limits.h"
#include "tools/export/number_format.h"
#include "tools/export/output_map.h"
#include "tools/export/stochastic_head.h"
#include "tools/export/tensor_access.h"

namespace flipnet::tools {
namespace {

using blob::Activation;

struct Build {
  const CheckpointSource& source;
  const ExportOptions& o;
  const KeyLayout& layout;
  const GopsConfig* gops;  // null without a GOPS run's config.json
  std::vector<std::string>* warnings;

  void warn(const std::string& message) const {
    if (warnings != nullptr) warnings->push_back(message);
  }
  const TensorMap& tensors() const { return source.tensors; }
  std::string key(const std::string& rest) const { return layout.prefix + rest; }
};

// What the checkpoint, config.json or public code says an activation is.
struct Known {
  std::optional<Activation> value;
  std::string from;  // "config.json policy_hidden_activation", "FlipNet.py default", ...
  bool from_config = false;
};

Activation pick(const Build& b, const std::optional<Activation>& flag, const char* flag_name,
                const Known& known, const std::string& missing) {
  if (flag) {
    if (known.value && known.from_config && *known.value != *flag)
      b.warn(std::string(flag_name) + " " + activation_flag_name(*flag) + " overrides " +
             known.from + " '" + activation_flag_name(*known.value) + "'");
    return *flag;
  }
  if (known.value) return *known.value;
  throw ToolError(missing + "; pass " + flag_name + " NAME");
}

void set_activations(std::vector<DenseSpec>* layers, Activation hidden, Activation output) {
  for (size_t i = 0; i < layers->size(); ++i)
    (*layers)[i].activation = i + 1 == layers->size() ? output : hidden;
}

struct ActivationFlags {
  std::optional<Activation> hidden, output;
  const char* hidden_name;
  const char* output_name;
};

// From the module classes of a whole-module pickle: each layer's own activation, unless a flag
// overrides it (a warning); config.json must agree with them.
void module_chain_activations(const Build& b, const DenseChain& chain,
                              std::vector<DenseSpec>* layers, const ActivationFlags& f,
                              const Known& hidden, const Known& output) {
  bool warned_hidden = false, warned_output = false;
  for (size_t i = 0; i < layers->size(); ++i) {
    const bool last = i + 1 == layers->size();
    const Activation from_module = chain.module_activations[i];
    const Known& known = last ? output : hidden;
    const std::string where = "the module classes of '" + (*layers)[i].source + "'s Sequential";
    if (known.from_config && known.value && *known.value != from_module)
      throw ToolError(known.from + " '" + activation_flag_name(*known.value) + "' disagrees with " +
                      where + " ('" + activation_flag_name(from_module) + "' after layer " +
                      (*layers)[i].source + ")");
    const std::optional<Activation>& flag = last ? f.output : f.hidden;
    bool& warned = last ? warned_output : warned_hidden;
    if (flag && *flag != from_module && !warned) {
      b.warn(std::string(last ? f.output_name : f.hidden_name) + " " + activation_flag_name(*flag) +
             " overrides " + where + " ('" + activation_flag_name(from_module) + "' after layer " +
             (*layers)[i].source + ")");
      warned = true;
    }
    (*layers)[i].activation = flag ? *flag : from_module;
  }
}

// Activations of one chain, in order: the flag, the module classes, config.json or the public
// code's default (`hidden`, `output`).
void chain_activations(const Build& b, const DenseChain& chain, std::vector<DenseSpec>* layers,
                       const ActivationFlags& f, const Known& hidden, const Known& output,
                       const std::string& missing_hidden) {
  if (!chain.module_activations.empty())
    return module_chain_activations(b, chain, layers, f, hidden, output);
  const bool has_hidden = layers->size() > 1;
  const Activation h = has_hidden ? pick(b, f.hidden, f.hidden_name, hidden, missing_hidden)
                                  : f.hidden.value_or(Activation::kIdentity);
  const Activation out = pick(b, f.output, f.output_name, output, "no output activation known");
  set_activations(layers, h, out);
}

// Hidden and output activations of the policy MLP (LipsNet: of f).
void policy_activations(const Build& b, const DenseChain& chain, ModelSpec* spec, Known hidden,
                        Known output, const std::string& missing_hidden) {
  if (b.gops != nullptr) {
    hidden = {gops_activation(b.gops->hidden_activation, "policy_hidden_activation"),
              "config.json policy_hidden_activation", true};
    output = {gops_activation(b.gops->output_activation, "policy_output_activation"),
              "config.json policy_output_activation", true};
  }
  chain_activations(b, chain, &spec->policy,
                    {b.o.activation, b.o.output_activation, "--activation", "--output-activation"},
                    hidden, output, missing_hidden);
}

DenseChain read_chain(const Build& b, const std::string& prefix) {
  return read_dense_chain(b.tensors(), prefix, &b.source.modules);
}

void build_flipnet(const Build& b, ModelSpec* spec) {
  spec->architecture = blob::Architecture::kFlipNet;
  spec->source_architecture = blob::SourceArchitecture::kFlipNet;
  const DenseChain chain = read_chain(b, b.key("mlp."));
  spec->policy = chain.layers;
  policy_activations(b, chain, spec, {}, {Activation::kTanh, "FlipNet.py default (nn.Tanh)"},
                     "FlipNet.py has no default hidden activation (its example uses nn.GELU) and "
                     "a state dict stores none");
  read_flipnet_filter(b.tensors(), b.layout.prefix, spec->policy.front().inputs, b.o, spec);
  // Gymnasium FrameStackObservation's defaults. A checkpoint does not record how its window was
  // built, and a wrong guess changes the first obs_len - 1 actions after every reset, so say so.
  spec->window_order = b.o.window_order.value_or(blob::WindowOrder::kOldestFirst);
  spec->window_pad = b.o.window_pad.value_or(blob::WindowPad::kFirst);
  if (b.o.window_order && b.o.window_pad) return;
  const char* missing = b.o.window_order ? "--window-pad"
                        : b.o.window_pad ? "--window-order"
                                         : "--window-order and --window-pad";
  b.warn(
      std::string(missing) +
      " not given: a checkpoint does not record how its window was built; using --window-order " +
      window_order_flag_name(spec->window_order) + " --window-pad " +
      window_pad_flag_name(spec->window_pad) +
      " (gymnasium FrameStackObservation's defaults; docs/exporter.md, 'Episode start')");
}

void build_k_network(const Build& b, ModelSpec* spec, const std::string& global_key,
                     const std::string& local_prefix, const Known& hidden, const Known& output) {
  if (has_tensor(b.tensors(), global_key)) {
    spec->lipschitz_k = blob::LipschitzK::kGlobal;
    spec->k_parameter = get_vector(b.tensors(), global_key, 1)[0];
    if (b.o.k_activation || b.o.k_output_activation)
      throw ToolError(std::string(b.o.k_activation ? "--k-activation" : "--k-output-activation") +
                      " applies only to a local K network, but the checkpoint has a global K (" +
                      global_key + ")");
    return;
  }
  spec->lipschitz_k = blob::LipschitzK::kLocal;
  const DenseChain chain = read_chain(b, local_prefix);
  spec->k_net = chain.layers;
  chain_activations(
      b, chain, &spec->k_net,
      {b.o.k_activation, b.o.k_output_activation, "--k-activation", "--k-output-activation"},
      hidden, output, "");
  if (spec->k_net.back().outputs != 1)
    throw ToolError("the local K network '" + local_prefix + "' gives " +
                    std::to_string(spec->k_net.back().outputs) + " outputs, expected 1");
}

void build_lipsnet(const Build& b, ModelSpec* spec) {
  spec->architecture = blob::Architecture::kLipsNet;
  spec->source_architecture = blob::SourceArchitecture::kLipsNet;
  const bool gops = b.layout.kind == LayoutKind::kGopsLipsNet;
  const DenseChain chain = read_chain(b, b.key(gops ? "pi.mlp." : "f_net."));
  spec->policy = chain.layers;
  if (gops) {
    policy_activations(b, chain, spec, {}, {Activation::kIdentity, "GOPS default ('linear')"},
                       "GOPS has no default hidden activation and no config.json "
                       "policy_hidden_activation was read");
    build_k_network(b, spec, b.key("pi.K.K"), b.key("pi.K.K."),
                    {Activation::kTanh, "GOPS lipsnet.py (nn.Tanh)", false},
                    {Activation::kSoftplus, "GOPS lipsnet.py (nn.Softplus)", false});
  } else {
    policy_activations(b, chain, spec, {Activation::kRelu, "lipsnet.py default (nn.ReLU)"},
                       {Activation::kIdentity, "lipsnet.py default (nn.Identity)"}, "");
    build_k_network(b, spec, b.key("k_net.k"), b.key("k_net.k."),
                    {Activation::kTanh, "lipsnet.py default (nn.Tanh)", false},
                    {Activation::kIdentity, "lipsnet.py default (nn.Identity)", false});
  }
  double eps = 1e-4;  // lipsnet.py default; GOPS DetermPolicy kwargs.get("eps", 1e-4)
  if (b.gops != nullptr && b.gops->lips_eps) eps = *b.gops->lips_eps;
  if (b.o.lips_eps) {
    if (b.gops != nullptr && b.gops->lips_eps && *b.gops->lips_eps != *b.o.lips_eps)
      b.warn("--lips-eps " + format_number(*b.o.lips_eps) + " overrides config.json policy_eps " +
             format_number(*b.gops->lips_eps));
    eps = *b.o.lips_eps;
  }
  if (!(eps > 0.0) || !std::isfinite(eps))
    throw ToolError("LipsNet eps must be positive and finite, got " + format_number(eps));
  spec->lips_eps = eps;
}

std::string mlp_chain_prefix(const KeyLayout& l) {
  if (l.kind == LayoutKind::kGopsMlp) return l.prefix + "pi.";
  if (l.kind == LayoutKind::kStochastic)
    return l.prefix + (l.head == "mlp_shared" ? "policy." : "mean.");
  return l.prefix;
}

void build_mlp(const Build& b, ModelSpec* spec) {
  spec->architecture = blob::Architecture::kMlp;
  const DenseChain chain = read_chain(b, mlp_chain_prefix(b.layout));
  spec->source_architecture = chain.spectral_norm ? blob::SourceArchitecture::kSpectralNormMlp
                                                  : blob::SourceArchitecture::kMlp;
  spec->policy = chain.layers;
  const bool gops =
      b.layout.kind == LayoutKind::kGopsMlp || b.layout.kind == LayoutKind::kStochastic;
  policy_activations(
      b, chain, spec, {},
      {Activation::kIdentity, gops ? "GOPS default ('linear')" : "nn.Identity (mlp() default)"},
      gops ? "GOPS has no default hidden activation and no config.json "
             "policy_hidden_activation was read"
           : "a plain MLP state dict stores no activation");
  if (b.layout.kind == LayoutKind::kStochastic) {
    spec->stochastic_distribution =
        stochastic_distribution(b.gops, b.source.modules, b.layout.prefix);
    spec->source.stochastic_head =
        b.layout.head == "mlp_shared"
            ? keep_mean_rows(&spec->policy, "GOPS StochaPolicy std_type mlp_shared")
            : "the mean network '" + mlp_chain_prefix(b.layout) + "' (std_type " + b.layout.head +
                  "; the log-std " + (b.layout.head == "parameter" ? "parameter" : "network") +
                  " is dropped)";
  } else if (b.o.stochastic_head_mean) {
    spec->source.stochastic_head = keep_mean_rows(&spec->policy, "--stochastic-head mean");
  }
}

void warn_unused_keys(const Build& b) {
  std::vector<std::string> unused;
  const std::string& p = b.layout.prefix;
  for (auto it = b.tensors().lower_bound(p);
       it != b.tensors().end() && it->first.compare(0, p.size(), p) == 0; ++it) {
    if (b.layout.keys.count(it->first) == 0) unused.push_back(it->first);
  }
  if (unused.empty()) return;
  std::string list;
  for (size_t i = 0; i < unused.size() && i < 6; ++i) list += " " + unused[i];
  if (unused.size() > 6) list += " ... (" + std::to_string(unused.size()) + " in all)";
  b.warn("keys under prefix '" + p + "' that the " + layout_kind_name(b.layout.kind) +
         " does not use were ignored:" + list);
}

void check_dimensions(const ModelSpec& spec) {
  for (const auto* net : {&spec.policy, &spec.k_net}) {
    if (net->size() > blob::kMaxLayers)
      throw ToolError("the " + std::string(net == &spec.policy ? "policy" : "K") + " network has " +
                      std::to_string(net->size()) + " layers; the runtime runs at most " +
                      std::to_string(blob::kMaxLayers));
  }
  if (spec.obs_dim == 0 || spec.action_dim == 0)
    throw ToolError("the network has obs_dim " + std::to_string(spec.obs_dim) + " and action_dim " +
                    std::to_string(spec.action_dim) + "; both must be positive");
  if (!spec.k_net.empty() && spec.k_net.front().inputs != spec.obs_dim)
    throw ToolError("the local K network takes " + std::to_string(spec.k_net.front().inputs) +
                    " inputs but f takes obs_dim " + std::to_string(spec.obs_dim));
}

void set_observation_scale(const Build& b, ModelSpec* spec) {
  spec->input_scale = b.gops != nullptr ? b.gops->obs_scale : std::vector<double>{};
  spec->input_shift = b.gops != nullptr ? b.gops->obs_shift : std::vector<double>{};
  if (b.o.obs_scale) {
    if (!spec->input_scale.empty() && spec->input_scale != *b.o.obs_scale)
      b.warn("--obs-scale overrides config.json obs_scale " + format_list(spec->input_scale));
    spec->input_scale = *b.o.obs_scale;
  }
  if (b.o.obs_shift) {
    if (!spec->input_shift.empty() && spec->input_shift != *b.o.obs_shift)
      b.warn("--obs-shift overrides config.json obs_shift " + format_list(spec->input_shift));
    spec->input_shift = *b.o.obs_shift;
  }
  const char* from_scale = b.o.obs_scale ? "--obs-scale" : "config.json obs_scale";
  const char* from_shift = b.o.obs_shift ? "--obs-shift" : "config.json obs_shift";
  for (const auto& [values, from] :
       {std::pair{&spec->input_scale, from_scale}, std::pair{&spec->input_shift, from_shift}}) {
    if (!values->empty() && values->size() != spec->obs_dim)
      throw ToolError(std::string(from) + " has " + std::to_string(values->size()) +
                      " values but the network takes obs_dim " + std::to_string(spec->obs_dim));
    check_float32_values(*values, from);
  }
}

}  // namespace

ModelSpec build_model_spec(const CheckpointSource& source, const ExportOptions& o,
                           std::vector<std::string>* warnings) {
  check_flag_combinations(o);
  const KeyLayout layout = select_key_layout(source.tensors, o.arch, o.prefix);
  check_flags_for_arch(o, layout_arch(layout), "detected as " + describe_layout(layout));
  const Build b{source, o, layout, source.gops ? &*source.gops : nullptr, warnings};
  if (b.gops != nullptr) check_gops_layout(*b.gops, layout);
  warn_unused_keys(b);

  ModelSpec spec;
  switch (layout.kind) {
    case LayoutKind::kFlipNet:
      build_flipnet(b, &spec);
      break;
    case LayoutKind::kLipsNet:
    case LayoutKind::kGopsLipsNet:
      build_lipsnet(b, &spec);
      break;
    case LayoutKind::kGopsMlp:
    case LayoutKind::kStochastic:
    case LayoutKind::kMlp:
      build_mlp(b, &spec);
      break;
  }
  if (b.gops != nullptr) apply_gops_shapes(*b.gops, &spec);
  spec.obs_dim = spec.policy.front().inputs;
  spec.action_dim = spec.policy.back().outputs;
  check_dimensions(spec);
  check_model_limits(spec);
  set_observation_scale(b, &spec);
  settle_output_map(source.tensors, layout, b.gops, o, &spec, warnings);

  spec.source.path = source.path;
  spec.source.format = source.format;
  spec.source.sha256 = source.sha256;
  spec.source.prefix = layout.prefix;
  spec.source.layout = describe_layout(layout);
  spec.source.iteration_file = b.gops != nullptr ? b.gops->iteration_file : "";
  spec.source.entry = source.entry;
  if (!spec.source.stochastic_head.empty() && spec.output_map != blob::OutputMap::kNone)
    spec.source.stochastic_head +=
        ", then output map " + std::string(output_map_flag_name(spec.output_map)) +
        (spec.stochastic_distribution.empty() ? std::string()
                                              : " (" + spec.stochastic_distribution + ".mode())");
  spec.source.flags = describe_flags(o);
  return spec;
}

}  // namespace flipnet::tools

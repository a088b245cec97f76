#include "tools/export/blob_plan.h"

#include <cfloat>
#include <cmath>

#include "tools/common/tool_error.h"
#include "tools/export/activation_math.h"
#include "tools/export/batch_norm_fold.h"
#include "tools/export/number_format.h"
#include "tools/export/spectral_kernel.h"
#include "tools/export/tensor_access.h"
#include "tools/export/version.h"

namespace flipnet::tools {
namespace {

using blob::TensorRole;

std::vector<float> to_float32(const std::vector<double>& values, const std::string& name) {
  check_float32_values(values, name);
  std::vector<float> out(values.size());
  for (size_t i = 0; i < values.size(); ++i) out[i] = static_cast<float>(values[i]);
  return out;
}

std::vector<float> complex_to_float32(const std::vector<Complex>& values, const std::string& name) {
  std::vector<double> flat;
  for (const Complex& c : values) flat.push_back(c.real()), flat.push_back(c.imag());
  return to_float32(flat, name);
}

void add(BlobPlan* plan, TensorRole role, uint32_t rows, uint32_t cols, std::vector<float> values,
         const std::string& name, blob::Network network = blob::Network::kPolicy,
         uint32_t index = 0, blob::DataType dtype = blob::DataType::kFloat32) {
  PlannedTensor t;
  t.role = role, t.network = network, t.index = index, t.rows = rows, t.cols = cols;
  t.dtype = dtype, t.values = std::move(values), t.name = name;
  plan->tensors.push_back(std::move(t));
}

void add_layers(BlobPlan* plan, const std::vector<DenseSpec>& layers, blob::Network network) {
  const char* net = network == blob::Network::kPolicy ? "policy" : "K";
  for (uint32_t i = 0; i < layers.size(); ++i) {
    const DenseSpec& l = layers[i];
    blob::LayerRecord rec{};
    rec.network = static_cast<uint32_t>(network);
    rec.index = i;
    rec.inputs = l.inputs;
    rec.outputs = l.outputs;
    rec.activation = static_cast<uint32_t>(l.activation);
    plan->layers.push_back(rec);
    const std::string name =
        std::string(net) + " layer " + std::to_string(i) + " (" + l.source + ")";
    add(plan, TensorRole::kLayerWeight, l.outputs, l.inputs, to_float32(l.weight, name + " weight"),
        name + " weight", network, i);
    add(plan, TensorRole::kLayerBias, l.outputs, 1, to_float32(l.bias, name + " bias"),
        name + " bias", network, i);
  }
}

bool all_equal(const std::vector<double>& v, double value) {
  for (double x : v) {
    if (x != value) return false;
  }
  return true;
}

void add_input_stage(BlobPlan* plan, const ModelSpec& s) {
  if (!s.input_scale.empty() && !all_equal(s.input_scale, 1.0))
    add(plan, TensorRole::kInputScale, s.obs_dim, 1, to_float32(s.input_scale, "input scale"),
        "input scale");
  if (!s.input_shift.empty() && !all_equal(s.input_shift, 0.0))
    add(plan, TensorRole::kInputShift, s.obs_dim, 1, to_float32(s.input_shift, "input shift"),
        "input shift");
  if (s.norm == NormSpec::kBatchNorm) {
    const AffineFold fold = fold_batch_norm(s.norm_weight, s.norm_bias, s.norm_running_mean,
                                            s.norm_running_var, s.norm_eps);
    const std::string from = " (BatchNorm folded from " + s.source.prefix + "norm_layer.*)";
    add(plan, TensorRole::kNormScale, s.obs_dim, 1, to_float32(fold.scale, "norm scale" + from),
        "norm scale" + from);
    add(plan, TensorRole::kNormShift, s.obs_dim, 1, to_float32(fold.shift, "norm shift" + from),
        "norm shift" + from);
  } else if (s.norm == NormSpec::kLayerNorm) {
    add(plan, TensorRole::kNormScale, s.obs_dim, 1,
        to_float32(s.norm_weight, s.source.prefix + "norm_layer.weight"),
        "norm scale (LayerNorm weight)");
    add(plan, TensorRole::kNormShift, s.obs_dim, 1,
        to_float32(s.norm_bias, s.source.prefix + "norm_layer.bias"),
        "norm shift (LayerNorm bias)");
  }
  if (s.filter == blob::FilterKind::kSpectral2d) {
    const std::string name = "spectral kernel G (from " + s.source.prefix + "filter_kernel)";
    add(plan, TensorRole::kSpectralKernel, s.obs_len, s.obs_dim / 2 + 1,
        complex_to_float32(spectral_g(s.kernel, s.obs_len, s.obs_dim), name), name,
        blob::Network::kPolicy, 0, blob::DataType::kComplex64);
  } else if (s.filter == blob::FilterKind::kTemporalFir) {
    const std::string name = "temporal taps (from " + s.source.prefix + "filter_kernel)";
    add(plan, TensorRole::kTemporalTaps, s.obs_len, s.obs_dim,
        to_float32(temporal_taps(s.kernel, s.obs_len, s.obs_dim), name), name);
  }
}

void add_output_stage(BlobPlan* plan, const ModelSpec& s) {
  if (s.lipschitz_k == blob::LipschitzK::kGlobal) {
    const double k = activate(blob::Activation::kSoftplus, s.k_parameter);
    if (!(k >= static_cast<double>(FLT_MIN)))
      throw ToolError("the global LipsNet K = softplus(" + format_number(s.k_parameter) +
                      ") = " + format_number(k) + " is not a positive normal float32");
    add(plan, TensorRole::kLipschitzConstant, 1, 1, to_float32({k}, "Lipschitz constant"),
        "Lipschitz constant softplus(k)");
  }
  if (s.output_map == blob::OutputMap::kLimits) {
    add(plan, TensorRole::kActionLow, s.action_dim, 1, to_float32(s.action_low, "action low"),
        "action low");
    add(plan, TensorRole::kActionHigh, s.action_dim, 1, to_float32(s.action_high, "action high"),
        "action high");
  }
}

std::string one_line(std::string value) {
  for (char& c : value) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return value;
}

}  // namespace

const char* architecture_name(blob::Architecture a) {
  switch (a) {
    case blob::Architecture::kFlipNet:
      return "flipnet";
    case blob::Architecture::kMlp:
      return "mlp";
    case blob::Architecture::kLipsNet:
      return "lipsnet";
  }
  return "unknown";
}

const char* source_architecture_name(blob::SourceArchitecture a) {
  switch (a) {
    case blob::SourceArchitecture::kFlipNet:
      return "flipnet";
    case blob::SourceArchitecture::kMlp:
      return "mlp";
    case blob::SourceArchitecture::kLipsNet:
      return "lipsnet";
    case blob::SourceArchitecture::kSpectralNormMlp:
      return "mlp-sn";
  }
  return "unknown";
}

std::string blob_metadata(const ModelSpec& s) {
  std::string m;
  auto line = [&m](const char* key, const std::string& value) {
    m += std::string(key) + "=" + one_line(value) + "\n";
  };
  line("exporter_version", kExporterVersion);
  line("source_path", s.source.path);
  line("source_format", s.source.format);
  line("source_sha256", s.source.sha256);
  line("source_architecture", source_architecture_name(s.source_architecture));
  line("source_layout", s.source.layout);
  line("source_prefix", s.source.prefix);
  if (!s.source.iteration_file.empty()) line("source_iteration_file", s.source.iteration_file);
  if (!s.source.entry.empty()) line("source_entry", s.source.entry);
  if (!s.source.stochastic_head.empty()) line("source_stochastic_head", s.source.stochastic_head);
  line("created_by_flags", s.source.flags);
  return m;
}

BlobPlan plan_blob(const ModelSpec& s, const SelfTestVector& test) {
  BlobPlan plan;
  blob::ModelRecord& m = plan.model;
  m.architecture = static_cast<uint32_t>(s.architecture);
  m.obs_dim = s.obs_dim;
  m.obs_len = s.obs_len;
  m.action_dim = s.action_dim;
  m.filter = static_cast<uint32_t>(s.filter);
  m.input_norm =
      static_cast<uint32_t>(s.norm == NormSpec::kBatchNorm   ? blob::InputNorm::kAffine
                            : s.norm == NormSpec::kLayerNorm ? blob::InputNorm::kLayerNorm
                                                             : blob::InputNorm::kNone);
  m.window_order = static_cast<uint32_t>(s.window_order);
  m.window_pad = static_cast<uint32_t>(s.window_pad);
  m.output_map = static_cast<uint32_t>(s.output_map);
  m.lipschitz_k = static_cast<uint32_t>(s.lipschitz_k);
  m.policy_layer_count = static_cast<uint32_t>(s.policy.size());
  m.k_layer_count = static_cast<uint32_t>(s.k_net.size());
  m.lips_eps =
      s.architecture == blob::Architecture::kLipsNet ? static_cast<float>(s.lips_eps) : 0.0f;
  m.norm_eps = s.norm == NormSpec::kLayerNorm ? static_cast<float>(s.norm_eps) : 0.0f;
  m.self_test_tolerance = static_cast<float>(test.tolerance);
  m.source_architecture = static_cast<uint32_t>(s.source_architecture);

  add_input_stage(&plan, s);
  add_layers(&plan, s.policy, blob::Network::kPolicy);
  add_layers(&plan, s.k_net, blob::Network::kLipschitzK);
  add_output_stage(&plan, s);
  add(&plan, TensorRole::kSelfTestInput, test.steps, s.obs_dim,
      to_float32(test.inputs, "self-test input"), "self-test input");
  add(&plan, TensorRole::kSelfTestOutput, 1, s.action_dim,
      to_float32(test.expected, "self-test output"), "self-test output");
  plan.metadata = blob_metadata(s);
  return plan;
}

}  // namespace flipnet::tools

#include "runtime/model.h"

#include <cmath>

#include "runtime/activation.h"
#include "runtime/self_test_budget.h"

namespace flipnet {
namespace {

using blob::TensorRole;
// Widths and windows the Policy's arena and loops are sized for; the exporter's own limits
// (tools/export/model_limits.h) sit at or below them.
constexpr uint32_t kMaxDimension = 65536;
constexpr uint32_t kMaxWindow = 4096;

bool finite_positive(float x) {
  return std::isfinite(x) && x > 0.0f;
}

// Tensors are looked up by (role, network, index); each may appear once, and every tensor in the
// directory must be one the model uses, so nothing in a blob is silently ignored.
class TensorClaims {
 public:
  explicit TensorClaims(const BlobView& view) : view_(view) {}

  Status check_unique() const {
    for (uint32_t i = 0; i < view_.tensor_count(); ++i) {
      const auto* a = view_.tensor(i).record;
      if (a->role < static_cast<uint32_t>(TensorRole::kLayerWeight) ||
          a->role > static_cast<uint32_t>(TensorRole::kSelfTestOutput))
        return Status::Error(ErrorCode::kUnknownEnumValue, "tensor role", i);
      for (uint32_t j = 0; j < i; ++j) {
        const auto* b = view_.tensor(j).record;
        if (a->role == b->role && a->network == b->network && a->index == b->index)
          return Status::Error(ErrorCode::kTensorDuplicate, "tensor", i);
      }
    }
    return Status::Ok();
  }

  // Finds a tensor and checks its shape and type; absent is fine when !required.
  Status take(TensorRole role, blob::Network network, uint32_t index, uint32_t rows, uint32_t cols,
              blob::DataType dtype, bool required, const char* what, TensorView* out) {
    *out = view_.find(role, network, index);
    if (out->record == nullptr) {
      return required ? Status::Error(ErrorCode::kTensorMissing, what, index) : Status::Ok();
    }
    if (out->rows != rows || out->cols != cols ||
        out->record->dtype != static_cast<uint32_t>(dtype))
      return Status::Error(ErrorCode::kShapeMismatch, what, index);
    ++claimed_;
    return Status::Ok();
  }
  Status take_vector(TensorRole role, uint32_t length, bool required, const char* what,
                     const float** out) {
    TensorView v;
    FLIPNET_RETURN_IF_ERROR(take(role, blob::Network::kPolicy, 0, length, 1,
                                 blob::DataType::kFloat32, required, what, &v));
    *out = v.data;
    return Status::Ok();
  }
  Status check_all_claimed() const {
    if (claimed_ != view_.tensor_count())
      return Status::Error(ErrorCode::kShapeMismatch, "tensor directory has tensors no layer uses");
    return Status::Ok();
  }
  // Self-test tensors have a free row count, so they are claimed by the caller.
  void claim_extra() { ++claimed_; }

 private:
  const BlobView& view_;
  uint32_t claimed_ = 0;
};

Status check_enums(const blob::ModelRecord& m) {
  if (m.architecture < 1 || m.architecture > 3)
    return Status::Error(ErrorCode::kUnknownEnumValue, "architecture");
  if (m.filter > 2) return Status::Error(ErrorCode::kUnknownEnumValue, "filter");
  if (m.input_norm > 2) return Status::Error(ErrorCode::kUnknownEnumValue, "input norm");
  if (m.window_order > 1) return Status::Error(ErrorCode::kUnknownEnumValue, "window order");
  if (m.window_pad > 2) return Status::Error(ErrorCode::kUnknownEnumValue, "window padding");
  if (m.output_map > 2) return Status::Error(ErrorCode::kUnknownEnumValue, "output map");
  if (m.lipschitz_k > 2) return Status::Error(ErrorCode::kUnknownEnumValue, "Lipschitz K");
  if (m.source_architecture < 1 || m.source_architecture > 4)
    return Status::Error(ErrorCode::kUnknownEnumValue, "source architecture");
  for (uint32_t word : m.reserved) {
    if (word != 0) return Status::Error(ErrorCode::kUnknownEnumValue, "model reserved fields");
  }
  return Status::Ok();
}

Status check_combination(const Model& m) {
  const bool flipnet = m.architecture == blob::Architecture::kFlipNet;
  const bool lipsnet = m.architecture == blob::Architecture::kLipsNet;
  if (m.obs_dim == 0 || m.obs_dim > kMaxDimension)
    return Status::Error(ErrorCode::kBadDimension, "obs_dim");
  if (m.action_dim == 0 || m.action_dim > kMaxDimension)
    return Status::Error(ErrorCode::kBadDimension, "action_dim");
  if (m.obs_len == 0 || m.obs_len > kMaxWindow || (!flipnet && m.obs_len != 1))
    return Status::Error(ErrorCode::kBadDimension, "obs_len");
  if (flipnet != (m.filter != blob::FilterKind::kNone))
    return Status::Error(ErrorCode::kShapeMismatch, "filter: FlipNet needs one, others none");
  if (m.filter != blob::FilterKind::kSpectral2d && m.input_norm != blob::InputNorm::kNone)
    return Status::Error(ErrorCode::kShapeMismatch, "input norm without the 2-D filter");
  if (lipsnet != (m.lipschitz_k != blob::LipschitzK::kNone))
    return Status::Error(ErrorCode::kShapeMismatch, "Lipschitz K: LipsNet needs one, others none");
  if (lipsnet && !finite_positive(m.lips_eps))
    return Status::Error(ErrorCode::kBadArgument, "LipsNet eps must be finite and positive");
  if (m.input_norm == blob::InputNorm::kLayerNorm && !finite_positive(m.norm_eps))
    return Status::Error(ErrorCode::kBadArgument, "LayerNorm eps must be finite and positive");
  return Status::Ok();
}

// Layers of one network, in order, chained from `inputs` to `outputs`.
Status take_layers(const BlobView& view, TensorClaims* claims, blob::Network network,
                   uint32_t count, uint32_t inputs, uint32_t outputs, DenseLayer* layers) {
  const char* name = network == blob::Network::kPolicy ? "policy layer" : "K layer";
  if (count == 0 || count > blob::kMaxLayers)
    return Status::Error(ErrorCode::kTooManyLayers, name, count);
  uint32_t found = 0;
  for (uint32_t r = 0; r < view.layer_count(); ++r) {
    const blob::LayerRecord& rec = view.layer(r);
    if (rec.network != static_cast<uint32_t>(network)) continue;
    if (rec.index != found) return Status::Error(ErrorCode::kShapeMismatch, name, rec.index);
    if (found == count) return Status::Error(ErrorCode::kTooManyLayers, name, rec.index);
    if (rec.reserved != 0) return Status::Error(ErrorCode::kUnknownEnumValue, "layer reserved", r);
    if (!is_known_activation(rec.activation))
      return Status::Error(ErrorCode::kUnknownEnumValue, "layer activation", r);
    const uint32_t expected_in = found == 0 ? inputs : layers[found - 1].outputs;
    if (rec.inputs != expected_in || rec.outputs == 0 || rec.outputs > kMaxDimension)
      return Status::Error(ErrorCode::kShapeMismatch, name, found);
    TensorView w, b;
    FLIPNET_RETURN_IF_ERROR(claims->take(TensorRole::kLayerWeight, network, found, rec.outputs,
                                         rec.inputs, blob::DataType::kFloat32, true, "layer weight",
                                         &w));
    FLIPNET_RETURN_IF_ERROR(claims->take(TensorRole::kLayerBias, network, found, rec.outputs, 1,
                                         blob::DataType::kFloat32, true, "layer bias", &b));
    DenseLayer& layer = layers[found];
    layer.weight = w.data;
    layer.bias = b.data;
    layer.inputs = rec.inputs;
    layer.outputs = rec.outputs;
    layer.activation = static_cast<blob::Activation>(rec.activation);
    layer.kernels = &kernels::best_kernels();
    ++found;
  }
  if (found != count) return Status::Error(ErrorCode::kShapeMismatch, name, found);
  if (layers[count - 1].outputs != outputs)
    return Status::Error(ErrorCode::kShapeMismatch, name, count - 1);
  return Status::Ok();
}

Status take_self_test(const BlobView& view, TensorClaims* claims, Model* m) {
  m->self_test_input = view.find(TensorRole::kSelfTestInput);
  m->self_test_output = view.find(TensorRole::kSelfTestOutput);
  const bool has_in = m->self_test_input.record != nullptr;
  const bool has_out = m->self_test_output.record != nullptr;
  if (has_in != has_out) return Status::Error(ErrorCode::kTensorMissing, "self-test pair");
  if (!has_in) return Status::Ok();
  const auto f32 = static_cast<uint32_t>(blob::DataType::kFloat32);
  if (m->self_test_input.cols != m->obs_dim || m->self_test_input.rows == 0 ||
      m->self_test_input.record->dtype != f32)
    return Status::Error(ErrorCode::kShapeMismatch, "self-test input");
  if (m->self_test_output.rows != 1 || m->self_test_output.cols != m->action_dim ||
      m->self_test_output.record->dtype != f32)
    return Status::Error(ErrorCode::kShapeMismatch, "self-test output");
  if (!finite_positive(m->self_test_tolerance))
    return Status::Error(ErrorCode::kBadArgument, "self-test tolerance");
  // The layers are taken by now, so the step's cost is known before any row runs.
  FLIPNET_RETURN_IF_ERROR(check_self_test_budget(*m, m->self_test_input.rows));
  claims->claim_extra();
  claims->claim_extra();
  return Status::Ok();
}

Status take_tensors(const BlobView& view, TensorClaims* claims, Model* m) {
  FLIPNET_RETURN_IF_ERROR(take_layers(view, claims, blob::Network::kPolicy, m->policy_layer_count,
                                      m->obs_dim, m->action_dim, m->policy_layers));
  if (m->lipschitz_k == blob::LipschitzK::kLocal) {
    FLIPNET_RETURN_IF_ERROR(take_layers(view, claims, blob::Network::kLipschitzK, m->k_layer_count,
                                        m->obs_dim, 1, m->k_layers));
  } else if (m->k_layer_count != 0) {
    return Status::Error(ErrorCode::kShapeMismatch, "K layers without a local K network");
  }
  if (m->lipschitz_k == blob::LipschitzK::kGlobal) {
    const float* k = nullptr;
    FLIPNET_RETURN_IF_ERROR(
        claims->take_vector(TensorRole::kLipschitzConstant, 1, true, "Lipschitz constant", &k));
    if (!finite_positive(*k))
      return Status::Error(ErrorCode::kBadArgument, "Lipschitz constant must be positive");
    m->lipschitz_constant = *k;
  }
  FLIPNET_RETURN_IF_ERROR(claims->take_vector(TensorRole::kInputScale, m->obs_dim, false,
                                              "input scale", &m->input_scale));
  FLIPNET_RETURN_IF_ERROR(claims->take_vector(TensorRole::kInputShift, m->obs_dim, false,
                                              "input shift", &m->input_shift));
  const bool norm = m->input_norm != blob::InputNorm::kNone;
  FLIPNET_RETURN_IF_ERROR(
      claims->take_vector(TensorRole::kNormScale, m->obs_dim, norm, "norm scale", &m->norm_scale));
  FLIPNET_RETURN_IF_ERROR(
      claims->take_vector(TensorRole::kNormShift, m->obs_dim, norm, "norm shift", &m->norm_shift));
  if (!norm && (m->norm_scale != nullptr || m->norm_shift != nullptr))
    return Status::Error(ErrorCode::kShapeMismatch, "norm tensors without an input norm");

  TensorView v;
  if (m->filter == blob::FilterKind::kSpectral2d) {
    FLIPNET_RETURN_IF_ERROR(claims->take(TensorRole::kSpectralKernel, blob::Network::kPolicy, 0,
                                         m->obs_len, m->obs_dim / 2 + 1, blob::DataType::kComplex64,
                                         true, "spectral kernel", &v));
    m->spectral_kernel = v.data;
  } else if (m->filter == blob::FilterKind::kTemporalFir) {
    FLIPNET_RETURN_IF_ERROR(claims->take(TensorRole::kTemporalTaps, blob::Network::kPolicy, 0,
                                         m->obs_len, m->obs_dim, blob::DataType::kFloat32, true,
                                         "temporal taps", &v));
    m->temporal_taps = v.data;
  }
  const bool limits = m->output_map == blob::OutputMap::kLimits;
  FLIPNET_RETURN_IF_ERROR(claims->take_vector(TensorRole::kActionLow, m->action_dim, limits,
                                              "action low", &m->action_low));
  FLIPNET_RETURN_IF_ERROR(claims->take_vector(TensorRole::kActionHigh, m->action_dim, limits,
                                              "action high", &m->action_high));
  if (limits) {
    for (uint32_t i = 0; i < m->action_dim; ++i) {
      if (!(m->action_low[i] <= m->action_high[i]))
        return Status::Error(ErrorCode::kBadArgument, "action low above action high", i);
      if (!std::isfinite(m->action_high[i] - m->action_low[i]))
        return Status::Error(ErrorCode::kBadArgument, "action range overflows float", i);
    }
  }
  FLIPNET_RETURN_IF_ERROR(take_self_test(view, claims, m));
  return claims->check_all_claimed();
}

}  // namespace

uint32_t Model::widest_layer() const {
  uint32_t widest = obs_dim;
  for (uint32_t i = 0; i < policy_layer_count; ++i)
    widest = policy_layers[i].outputs > widest ? policy_layers[i].outputs : widest;
  for (uint32_t i = 0; i < k_layer_count; ++i)
    widest = k_layers[i].outputs > widest ? k_layers[i].outputs : widest;
  return widest;
}

Status prepare_model(const BlobView& view, Model* out) {
  if (out == nullptr) return Status::Error(ErrorCode::kBadArgument, "prepare_model output");
  *out = Model();
  const blob::ModelRecord& r = view.model();
  FLIPNET_RETURN_IF_ERROR(check_enums(r));
  Model m;
  m.architecture = static_cast<blob::Architecture>(r.architecture);
  m.source_architecture = static_cast<blob::SourceArchitecture>(r.source_architecture);
  m.obs_dim = r.obs_dim;
  m.obs_len = r.obs_len;
  m.action_dim = r.action_dim;
  m.filter = static_cast<blob::FilterKind>(r.filter);
  m.input_norm = static_cast<blob::InputNorm>(r.input_norm);
  m.window_order = static_cast<blob::WindowOrder>(r.window_order);
  m.window_pad = static_cast<blob::WindowPad>(r.window_pad);
  m.output_map = static_cast<blob::OutputMap>(r.output_map);
  m.lipschitz_k = static_cast<blob::LipschitzK>(r.lipschitz_k);
  m.lips_eps = r.lips_eps;
  m.norm_eps = r.norm_eps;
  m.self_test_tolerance = r.self_test_tolerance;
  m.policy_layer_count = r.policy_layer_count;
  m.k_layer_count = r.k_layer_count;
  FLIPNET_RETURN_IF_ERROR(check_combination(m));
  if (uint64_t{r.policy_layer_count} + r.k_layer_count != view.layer_count())
    return Status::Error(ErrorCode::kShapeMismatch, "layer count");

  TensorClaims claims(view);
  FLIPNET_RETURN_IF_ERROR(claims.check_unique());
  FLIPNET_RETURN_IF_ERROR(take_tensors(view, &claims, &m));
  *out = m;
  return Status::Ok();
}

}  // namespace flipnet

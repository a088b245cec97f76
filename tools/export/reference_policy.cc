#include "tools/export/reference_policy.h"

#include <cmath>

#include "tools/export/activation_math.h"
#include "tools/export/ortho_transforms.h"

namespace flipnet::tools {
namespace {

std::vector<double> normalized_row(const ModelSpec& spec, std::vector<double> row) {
  const size_t d = row.size();
  if (spec.norm == NormSpec::kLayerNorm) {
    double mean = 0.0, var = 0.0;
    for (double v : row) mean += v;
    mean /= static_cast<double>(d);
    for (double v : row) var += (v - mean) * (v - mean);
    var /= static_cast<double>(d);  // biased, as nn.LayerNorm
    for (size_t i = 0; i < d; ++i)
      row[i] = (row[i] - mean) / std::sqrt(var + spec.norm_eps) * spec.norm_weight[i] +
               spec.norm_bias[i];
  } else if (spec.norm == NormSpec::kBatchNorm) {
    for (size_t i = 0; i < d; ++i)
      row[i] = (row[i] - spec.norm_running_mean[i]) /
                   std::sqrt(spec.norm_running_var[i] + spec.norm_eps) * spec.norm_weight[i] +
               spec.norm_bias[i];
  }
  return row;
}

}  // namespace

std::vector<double> reference_network_input(const ModelSpec& spec,
                                            const std::vector<double>& observation) {
  std::vector<double> x = observation;
  for (size_t i = 0; i < x.size(); ++i) {
    const double shift = spec.input_shift.empty() ? 0.0 : spec.input_shift[i];
    const double scale = spec.input_scale.empty() ? 1.0 : spec.input_scale[i];
    x[i] = (x[i] + shift) * scale;
  }
  return x;
}

std::vector<double> reference_filter(const ModelSpec& spec, const std::vector<double>& window) {
  const uint32_t l = spec.obs_len, d = spec.obs_dim;
  const size_t rows = window.size() / d;
  // Rows beyond those given are zero after the norm, as rfft2(x, s=(L, D)) fills a short x.
  std::vector<double> x(size_t{l} * d, 0.0);
  for (size_t t = 0; t < rows; ++t) {
    const std::vector<double> row(window.begin() + size_t{t} * d,
                                  window.begin() + size_t{t + 1} * d);
    const std::vector<double> n = normalized_row(spec, row);
    std::copy(n.begin(), n.end(), x.begin() + size_t{t} * d);
  }
  std::vector<double> y;
  if (spec.filter == blob::FilterKind::kSpectral2d) {
    std::vector<Complex> f = rfft2_ortho(x, l, d);
    for (size_t i = 0; i < f.size(); ++i) f[i] *= spec.kernel[i];
    y = irfft2_ortho(f, l, d);
  } else {
    std::vector<Complex> f = rfft_rows_ortho(x, l, d);
    for (size_t i = 0; i < f.size(); ++i) f[i] *= spec.kernel[i];
    y = irfft_rows_ortho(f, l, d);
  }
  return std::vector<double>(y.begin(), y.begin() + d);  // x_f[..., 0, :]
}

MlpResult reference_mlp(const std::vector<DenseSpec>& layers, const std::vector<double>& x,
                        bool with_jacobian) {
  std::vector<double> a = x;
  const size_t n = x.size();
  std::vector<double> jac;  // rows(a) x n: d a / d x; empty for the identity before layer 0
  for (const DenseSpec& layer : layers) {
    std::vector<double> z(layer.outputs), next(layer.outputs);
    for (uint32_t r = 0; r < layer.outputs; ++r) {
      double sum = layer.bias[r];
      for (uint32_t c = 0; c < layer.inputs; ++c)
        sum += layer.weight[size_t{r} * layer.inputs + c] * a[c];
      z[r] = sum;
      next[r] = activate(layer.activation, sum);
    }
    if (with_jacobian) {
      // Row by row, with the inner loop along the contiguous rows of jac.
      std::vector<double> j(size_t{layer.outputs} * n, 0.0);
      for (uint32_t r = 0; r < layer.outputs; ++r) {
        double* out = &j[size_t{r} * n];
        const double* w = &layer.weight[size_t{r} * layer.inputs];
        if (jac.empty()) {
          for (size_t k = 0; k < n; ++k) out[k] = w[k];
        } else {
          for (uint32_t c = 0; c < layer.inputs; ++c) {
            const double* in = &jac[size_t{c} * n];
            for (size_t k = 0; k < n; ++k) out[k] += w[c] * in[k];
          }
        }
        const double slope = activation_derivative(layer.activation, z[r]);
        for (size_t k = 0; k < n; ++k) out[k] *= slope;
      }
      jac = std::move(j);
    }
    a = std::move(next);
  }
  return {a, jac};
}

std::vector<double> reference_head(const ModelSpec& spec, const std::vector<double>& features) {
  if (spec.architecture != blob::Architecture::kLipsNet)
    return reference_mlp(spec.policy, features, false).output;
  const MlpResult f = reference_mlp(spec.policy, features, true);
  double frobenius = 0.0;
  for (double v : f.jacobian) frobenius += v * v;
  frobenius = std::sqrt(frobenius);
  const double k = spec.lipschitz_k == blob::LipschitzK::kGlobal
                       ? activate(blob::Activation::kSoftplus, spec.k_parameter)
                       : reference_mlp(spec.k_net, features, false).output[0];
  std::vector<double> y = f.output;
  for (double& v : y) v = k * v / (frobenius + spec.lips_eps);
  return y;
}

std::vector<double> reference_output_map(const ModelSpec& spec, std::vector<double> y) {
  for (size_t i = 0; i < y.size(); ++i) {
    if (spec.output_map == blob::OutputMap::kTanh) {
      y[i] = std::tanh(y[i]);
    } else if (spec.output_map == blob::OutputMap::kLimits) {
      const double lo = spec.action_low[i], hi = spec.action_high[i];
      y[i] = (hi - lo) / 2.0 * std::tanh(y[i]) + (hi + lo) / 2.0;
    }
  }
  return y;
}

std::vector<double> ReferencePolicy::window() const {
  const ModelSpec& s = *spec_;
  const size_t d = s.obs_dim;
  const size_t have = inputs_.size() < s.obs_len ? inputs_.size() : s.obs_len;
  // A short history is the tensor of the rows received, as FlipNet.py is handed it.
  const size_t l = s.window_pad == blob::WindowPad::kShortHistory ? have : s.obs_len;
  const std::vector<double> pad = s.window_pad == blob::WindowPad::kFirst && !inputs_.empty()
                                      ? inputs_.front()
                                      : std::vector<double>(d, 0.0);
  std::vector<double> w(l * d);
  for (size_t age = 0; age < l; ++age) {  // age 0 = newest
    const std::vector<double>& row = age < have ? inputs_[inputs_.size() - 1 - age] : pad;
    const size_t position = s.window_order == blob::WindowOrder::kNewestFirst ? age : l - 1 - age;
    std::copy(row.begin(), row.end(), w.begin() + position * d);
  }
  return w;
}

void ReferencePolicy::observe(const std::vector<double>& observation) {
  inputs_.push_back(reference_network_input(*spec_, observation));
}

std::vector<double> ReferencePolicy::step(const std::vector<double>& observation) {
  const ModelSpec& s = *spec_;
  observe(observation);
  const std::vector<double> features =
      s.filter == blob::FilterKind::kNone ? inputs_.back() : reference_filter(s, window());
  head_ = reference_head(s, features);
  return reference_output_map(s, head_);
}

}  // namespace flipnet::tools

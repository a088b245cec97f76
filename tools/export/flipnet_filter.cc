#include "tools/export/flipnet_filter.h"

#include "tools/common/tool_error.h"
#include "tools/export/tensor_access.h"

namespace flipnet::tools {
namespace {

std::string str(int64_t v) {
  return std::to_string(v);
}

FftFlag choose_fft(const Tensor& k, int64_t d, const ExportOptions& o) {
  const int64_t rows = k.shape[0], cols = k.shape[1];
  const bool fits_2d = cols == d / 2 + 1;
  const bool fits_1d = cols == d;
  const std::string shape = "filter_kernel shape " + shape_text(k.shape);
  if (o.fft) {
    if (*o.fft == FftFlag::k2d && !fits_2d)
      throw ToolError("--fft 2d needs filter_kernel (obs_len, obs_dim//2+1, 2) = (L, " +
                      str(d / 2 + 1) + ", 2), but the " + shape + " does not fit obs_dim " +
                      str(d));
    if (*o.fft == FftFlag::k1d && !fits_1d)
      throw ToolError("--fft 1d needs filter_kernel (obs_len//2+1, obs_dim, 2) = (L//2+1, " +
                      str(d) + ", 2), but the " + shape + " does not fit obs_dim " + str(d));
    return *o.fft;
  }
  if (fits_2d && fits_1d)
    throw ToolError("the " + shape + " fits both the 2-D filter (obs_len " + str(rows) +
                    ") and the 1-D filter (obs_len " + str(2 * rows - 2) + " or " +
                    str(2 * rows - 1) + ") for obs_dim " + str(d) + "; pass --fft 2d or --fft 1d");
  if (!fits_2d && !fits_1d)
    throw ToolError("the " + shape + " fits neither the 2-D filter (L, " + str(d / 2 + 1) +
                    ", 2) nor the 1-D filter (L//2+1, " + str(d) + ", 2) for obs_dim " + str(d) +
                    " (the MLP's input size)");
  return fits_2d ? FftFlag::k2d : FftFlag::k1d;
}

uint32_t choose_obs_len(const Tensor& k, FftFlag fft, const ExportOptions& o) {
  const int64_t rows = k.shape[0];
  if (fft == FftFlag::k2d) {
    if (o.obs_len && *o.obs_len != rows)
      throw ToolError("--obs-len " + str(*o.obs_len) + " conflicts with the 2-D filter_kernel " +
                      shape_text(k.shape) + ", whose first axis is obs_len " + str(rows));
    return static_cast<uint32_t>(rows);
  }
  if (o.obs_len) {
    if (*o.obs_len / 2 + 1 != rows)
      throw ToolError("--obs-len " + str(*o.obs_len) + " needs a 1-D filter_kernel of " +
                      str(*o.obs_len / 2 + 1) + " rows (obs_len//2+1), but it has " + str(rows));
    return *o.obs_len;
  }
  if (rows == 1) return 1;  // 2*1-2 = 0 is no window
  throw ToolError("the 1-D filter_kernel " + shape_text(k.shape) + " has " + str(rows) +
                  " rows, which fits obs_len " + str(2 * rows - 2) + " or " + str(2 * rows - 1) +
                  " (rfft keeps obs_len//2+1 bins); pass --obs-len");
}

NormFlag detected_norm(const TensorMap& t, const std::string& p) {
  if (has_tensor(t, p + "norm_layer.running_mean") || has_tensor(t, p + "norm_layer.running_var"))
    return NormFlag::kBatch;
  if (has_tensor(t, p + "norm_layer.weight") || has_tensor(t, p + "norm_layer.bias"))
    return NormFlag::kLayer;
  return NormFlag::kNone;
}

std::vector<double> vector_or(const TensorMap& t, const std::string& key, int64_t n, double fill) {
  return has_tensor(t, key) ? get_vector(t, key, n)
                            : std::vector<double>(static_cast<size_t>(n), fill);
}

void read_norm(const TensorMap& t, const std::string& p, int64_t d, FftFlag fft,
               const ExportOptions& o, ModelSpec* spec) {
  const NormFlag found = detected_norm(t, p);
  if (fft == FftFlag::k1d && found != NormFlag::kNone)
    throw ToolError("the checkpoint has " + p +
                    "norm_layer.* with a 1-D filter_kernel, but "
                    "FlipNet applies its input norm only before the 2-D filter");
  if (o.norm && *o.norm != found)
    throw ToolError(std::string("--norm ") + norm_flag_name(*o.norm) +
                    " conflicts with the checkpoint, whose norm_layer.* keys say " +
                    norm_flag_name(found) +
                    (found == NormFlag::kBatch ? " (running_mean present)" : "") +
                    (found == NormFlag::kLayer ? " (weight/bias, no running statistics)" : "") +
                    (found == NormFlag::kNone ? " (no norm_layer.* keys)" : ""));
  const std::string n = p + "norm_layer.";
  if (found == NormFlag::kBatch) {
    spec->norm = NormSpec::kBatchNorm;
    spec->norm_running_mean = get_vector(t, n + "running_mean", d);
    spec->norm_running_var = get_vector(t, n + "running_var", d);
    for (size_t i = 0; i < spec->norm_running_var.size(); ++i) {
      if (spec->norm_running_var[i] < 0.0)
        throw ToolError("tensor '" + n + "running_var' is negative at element " +
                        std::to_string(i));
    }
  } else if (found == NormFlag::kLayer) {
    spec->norm = NormSpec::kLayerNorm;
  } else {
    return;
  }
  spec->norm_weight = vector_or(t, n + "weight", d, 1.0);  // affine=False: identity
  spec->norm_bias = vector_or(t, n + "bias", d, 0.0);
}

}  // namespace

void read_flipnet_filter(const TensorMap& tensors, const std::string& prefix, uint32_t obs_dim,
                         const ExportOptions& options, ModelSpec* spec) {
  const std::string key = prefix + "filter_kernel";
  const Tensor& k = get_tensor(tensors, key);
  if (k.shape.size() != 3 || k.shape[2] != 2 || k.shape[0] <= 0 || k.shape[1] <= 0)
    throw ToolError("tensor '" + key + "' has shape " + shape_text(k.shape) +
                    ", expected (rows, cols, 2) with the last axis (re, im)");
  const int64_t d = obs_dim;
  const FftFlag fft = choose_fft(k, d, options);
  spec->obs_len = choose_obs_len(k, fft, options);
  spec->filter =
      fft == FftFlag::k2d ? blob::FilterKind::kSpectral2d : blob::FilterKind::kTemporalFir;
  spec->kernel_rows = static_cast<uint32_t>(k.shape[0]);
  spec->kernel_cols = static_cast<uint32_t>(k.shape[1]);
  spec->kernel.resize(static_cast<size_t>(k.shape[0] * k.shape[1]));
  for (size_t i = 0; i < spec->kernel.size(); ++i)
    spec->kernel[i] = {k.values[2 * i], k.values[2 * i + 1]};
  read_norm(tensors, prefix, d, fft, options, spec);
}

}  // namespace flipnet::tools

#include "tools/export/spectral_norm.h"

#include <cmath>

#include "tools/common/tool_error.h"
#include "tools/export/number_format.h"
#include "tools/export/tensor_access.h"

namespace flipnet::tools {

double spectral_norm_sigma(const Tensor& weight_orig, const Tensor& u, const Tensor& v,
                           const std::string& name) {
  if (weight_orig.shape.empty() || weight_orig.shape[0] <= 0)
    throw ToolError("spectral norm of '" + name + "': weight_orig has shape " +
                    shape_text(weight_orig.shape));
  const int64_t rows = weight_orig.shape[0];
  const int64_t cols = weight_orig.numel() / rows;
  if (u.numel() != rows || v.numel() != cols)
    throw ToolError("spectral norm of '" + name + "': weight_u has " + std::to_string(u.numel()) +
                    " and weight_v " + std::to_string(v.numel()) + " values, but weight_orig " +
                    shape_text(weight_orig.shape) + " needs " + std::to_string(rows) + " and " +
                    std::to_string(cols));
  double sigma = 0.0;
  const size_t row_count = static_cast<size_t>(rows), col_count = static_cast<size_t>(cols);
  for (size_t r = 0; r < row_count; ++r) {
    double wv = 0.0;
    for (size_t c = 0; c < col_count; ++c)
      wv += weight_orig.values[r * col_count + c] * v.values[c];
    sigma += u.values[r] * wv;
  }
  if (!std::isfinite(sigma) || sigma == 0.0)
    throw ToolError("spectral norm of '" + name + "': sigma = u^T W v is " + format_number(sigma) +
                    ", cannot divide by it");
  return sigma;
}

std::vector<double> fold_spectral_norm(const Tensor& weight_orig, const Tensor& u, const Tensor& v,
                                       const std::string& name) {
  const double sigma = spectral_norm_sigma(weight_orig, u, v, name);
  std::vector<double> out(weight_orig.values.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = weight_orig.values[i] / sigma;
  return out;
}

}  // namespace flipnet::tools

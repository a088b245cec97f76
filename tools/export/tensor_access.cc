#include "tools/export/tensor_access.h"

#include <cfloat>
#include <cmath>

#include "tools/common/tool_error.h"
#include "tools/export/number_format.h"

namespace flipnet::tools {

bool has_tensor(const TensorMap& tensors, const std::string& key) {
  return tensors.find(key) != tensors.end();
}

void check_float32_values(const std::vector<double>& values, const std::string& name) {
  for (size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (std::isnan(v) || std::isinf(v))
      throw ToolError("tensor '" + name + "' has a non-finite value (" + format_number(v) +
                      ") at element " + std::to_string(i) + ": refusing to export it");
    if (std::fabs(v) > static_cast<double>(FLT_MAX))
      throw ToolError("tensor '" + name + "' has a value that overflows float32 (" +
                      format_number(v) + ") at element " + std::to_string(i));
  }
}

std::string shape_text(const std::vector<int64_t>& shape) {
  std::string out = "(";
  for (size_t i = 0; i < shape.size(); ++i) out += (i ? ", " : "") + std::to_string(shape[i]);
  return out + (shape.size() == 1 ? ",)" : ")");
}

const Tensor& get_tensor(const TensorMap& tensors, const std::string& key) {
  const auto it = tensors.find(key);
  if (it == tensors.end()) throw ToolError("checkpoint has no tensor '" + key + "'");
  const Tensor& t = it->second;
  if (static_cast<int64_t>(t.values.size()) != t.numel())
    throw ToolError("tensor '" + key + "' holds " + std::to_string(t.values.size()) +
                    " values but its shape " + shape_text(t.shape) + " needs " +
                    std::to_string(t.numel()));
  check_float32_values(t.values, key);
  return t;
}

const Tensor& get_tensor(const TensorMap& tensors, const std::string& key,
                         const std::vector<int64_t>& shape) {
  const Tensor& t = get_tensor(tensors, key);
  if (t.shape != shape)
    throw ToolError("tensor '" + key + "' has shape " + shape_text(t.shape) + ", expected " +
                    shape_text(shape));
  return t;
}

std::vector<double> get_vector(const TensorMap& tensors, const std::string& key, int64_t length) {
  const Tensor& t = get_tensor(tensors, key);
  const bool ok = (t.shape.size() == 1 && t.shape[0] == length) ||
                  (length == 1 && (t.shape.empty() || t.shape == std::vector<int64_t>{1}));
  if (!ok)
    throw ToolError("tensor '" + key + "' has shape " + shape_text(t.shape) + ", expected (" +
                    std::to_string(length) + ",)");
  return t.values;
}

}  // namespace flipnet::tools

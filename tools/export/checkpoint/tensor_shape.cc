#include "tools/export/checkpoint/tensor_shape.h"

namespace flipnet::tools {

std::optional<int64_t> checked_element_count(const std::vector<int64_t>& shape, int64_t limit) {
  int64_t nonzero_product = 1;
  bool has_zero = false;
  for (int64_t dim : shape) {
    if (dim < 0) return std::nullopt;
    if (dim == 0) {
      has_zero = true;
      continue;
    }
    if (dim > limit / nonzero_product) return std::nullopt;
    nonzero_product *= dim;
  }
  return has_zero ? 0 : nonzero_product;
}

std::string shape_to_string(const std::vector<int64_t>& shape) {
  std::string out = "(";
  for (size_t i = 0; i < shape.size(); ++i) {
    if (i > 0) out += ", ";
    out += std::to_string(shape[i]);
  }
  if (shape.size() == 1) out += ",";
  return out + ")";
}

}  // namespace flipnet::tools

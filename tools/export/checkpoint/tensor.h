// A checkpoint tensor after reading: dense, row-major, values widened to double so the exporter's
// folding and reference arithmetic lose nothing. Whatever the file stored (f16, bf16, f32, f64,
// integers, bool) ends up here; `source_dtype` keeps its name for messages and --inspect.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace flipnet::tools {

struct Tensor {
  std::vector<int64_t> shape;  // empty for a 0-dim tensor
  std::vector<double> values;  // product(shape) elements, row-major
  std::string source_dtype;    // "float32", "float16", "bfloat16", "float64", "int64", ...

  int64_t numel() const {
    int64_t n = 1;
    for (int64_t s : shape) n *= s;
    return n;
  }
};

// Parameter name -> tensor, sorted by name (std::map) so every walk over it is deterministic.
using TensorMap = std::map<std::string, Tensor>;

}  // namespace flipnet::tools

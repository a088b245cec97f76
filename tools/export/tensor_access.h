// Looking up checkpoint tensors with the checks every use needs: present, the expected shape, and
// every value finite and within float32 range (the blob stores float32). Errors name the key.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tools/export/checkpoint/tensor.h"

namespace flipnet::tools {

bool has_tensor(const TensorMap& tensors, const std::string& key);

// The tensor at `key`, checked finite and float32-representable; throws ToolError if absent.
const Tensor& get_tensor(const TensorMap& tensors, const std::string& key);

// As get_tensor, and the shape must be exactly `shape` ({} for a 0-dim tensor).
const Tensor& get_tensor(const TensorMap& tensors, const std::string& key,
                         const std::vector<int64_t>& shape);

// A vector of `length` values: shape (length,), or () / (1,) when length is 1.
std::vector<double> get_vector(const TensorMap& tensors, const std::string& key, int64_t length);

// Throws ToolError if a value is NaN, infinite or beyond float32's range.
void check_float32_values(const std::vector<double>& values, const std::string& name);

std::string shape_text(const std::vector<int64_t>& shape);  // "(3, 4)"

}  // namespace flipnet::tools

// Shape arithmetic shared by the readers: overflow-checked element counts and a printable form.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flipnet::tools {

// Largest tensor a reader densifies (64 Mi elements = 512 MiB of doubles). ECU policies are far
// smaller; the cap keeps a hostile stride-0 "expand" from asking for terabytes.
inline constexpr int64_t kMaxTensorElements = int64_t{1} << 26;

// Elements in a tensor of `shape` (1 for rank 0). nullopt if a dimension is negative or the
// product of the non-zero dimensions exceeds `limit` (so Tensor::numel() can never overflow).
std::optional<int64_t> checked_element_count(const std::vector<int64_t>& shape,
                                             int64_t limit = kMaxTensorElements);

// "(64, 3)", "()" for rank 0; the way PyTorch prints sizes.
std::string shape_to_string(const std::vector<int64_t>& shape);

}  // namespace flipnet::tools

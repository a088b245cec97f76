// safetensors files (docs/checkpoint-formats.md section 5): u64 LE header length N, N bytes of
// JSON, then the little-endian row-major tensor data. Checked like the reference implementation
// (huggingface/safetensors), plus duplicate keys, which the format forbids but JSON allows.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tools/export/checkpoint/tensor.h"

namespace flipnet::tools {

// `display_name` starts every message. Throws ToolError for: a file under 8 bytes, N above
// 100,000,000 or past the end, a header that is not a '{'-led UTF-8 JSON object, duplicate keys,
// unknown or unsupported dtypes (F8_*, F6_*, F4), data_offsets that are not contiguous from 0 in
// offset order, a byte length other than prod(shape) x element size, and trailing bytes.
// __metadata__ must map str to str and is not returned.
TensorMap read_safetensors(const std::vector<uint8_t>& bytes, const std::string& display_name);

}  // namespace flipnet::tools

// The element types a checkpoint storage can hold, their sizes, and their exact widening to double.
// Shared by the torch zip and safetensors readers so both name and convert types the same way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace flipnet::tools {

enum class ElementType {
  kFloat16,
  kBFloat16,
  kFloat32,
  kFloat64,
  kInt8,
  kUInt8,
  kInt16,
  kUInt16,
  kInt32,
  kUInt32,
  kInt64,
  kUInt64,
  kBool,
  kComplex64,   // two float32 (re, im)
  kComplex128,  // two float64 (re, im)
};

// Bytes per element (a complex element is both parts).
size_t element_size(ElementType type);

// The PyTorch dtype name ("float32", "bfloat16", "int64", ...), used as Tensor::source_dtype.
const char* element_type_name(ElementType type);

// Real values per element: 2 for complex (re, im), else 1.
inline size_t element_parts(ElementType type) {
  return type == ElementType::kComplex64 || type == ElementType::kComplex128 ? 2 : 1;
}

// `torch <Name>Storage` class name -> type ("FloatStorage" -> kFloat32); nullopt if not a known
// typed storage.
std::optional<ElementType> storage_class_type(const std::string& class_name);

// safetensors dtype string -> type ("F32" -> kFloat32); nullopt if unknown or unsupported.
std::optional<ElementType> safetensors_dtype(const std::string& dtype);

// Decodes the little-endian element at `bytes` (element_size(type) bytes) into `out`
// (element_parts(type) doubles). Floats widen exactly; 64-bit integers beyond 2^53 round to the
// nearest double (only counters such as num_batches_tracked are integer in a policy checkpoint).
void decode_element(const uint8_t* bytes, ElementType type, double* out);

}  // namespace flipnet::tools

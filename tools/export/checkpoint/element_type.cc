#include "tools/export/checkpoint/element_type.h"

#include <cmath>
#include <cstring>

namespace flipnet::tools {
namespace {

// Assembles little-endian bytes explicitly so the host's byte order does not matter.
uint64_t load_le(const uint8_t* bytes, size_t n) {
  uint64_t v = 0;
  for (size_t i = 0; i < n; ++i) v |= static_cast<uint64_t>(bytes[i]) << (8 * i);
  return v;
}

float bits_to_float(uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

double bits_to_double(uint64_t bits) {
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

// IEEE binary16 -> double, exact for every value including subnormals, inf and NaN.
double half_to_double(uint16_t h) {
  const bool negative = (h & 0x8000u) != 0;
  const int exponent = (h >> 10) & 0x1f;
  const int mantissa = h & 0x3ff;
  double magnitude;
  if (exponent == 0) {
    magnitude = std::ldexp(static_cast<double>(mantissa), -24);
  } else if (exponent == 31) {
    magnitude = mantissa == 0 ? HUGE_VAL : std::nan("");
  } else {
    magnitude = std::ldexp(static_cast<double>(mantissa | 0x400), exponent - 25);
  }
  return negative ? -magnitude : magnitude;
}

}  // namespace

size_t element_size(ElementType type) {
  switch (type) {
    case ElementType::kInt8:
    case ElementType::kUInt8:
    case ElementType::kBool:
      return 1;
    case ElementType::kFloat16:
    case ElementType::kBFloat16:
    case ElementType::kInt16:
    case ElementType::kUInt16:
      return 2;
    case ElementType::kFloat32:
    case ElementType::kInt32:
    case ElementType::kUInt32:
      return 4;
    case ElementType::kFloat64:
    case ElementType::kInt64:
    case ElementType::kUInt64:
    case ElementType::kComplex64:
      return 8;
    case ElementType::kComplex128:
      return 16;
  }
  return 1;
}

const char* element_type_name(ElementType type) {
  switch (type) {
    case ElementType::kFloat16:
      return "float16";
    case ElementType::kBFloat16:
      return "bfloat16";
    case ElementType::kFloat32:
      return "float32";
    case ElementType::kFloat64:
      return "float64";
    case ElementType::kInt8:
      return "int8";
    case ElementType::kUInt8:
      return "uint8";
    case ElementType::kInt16:
      return "int16";
    case ElementType::kUInt16:
      return "uint16";
    case ElementType::kInt32:
      return "int32";
    case ElementType::kUInt32:
      return "uint32";
    case ElementType::kInt64:
      return "int64";
    case ElementType::kUInt64:
      return "uint64";
    case ElementType::kBool:
      return "bool";
    case ElementType::kComplex64:
      return "complex64";
    case ElementType::kComplex128:
      return "complex128";
  }
  return "?";
}

std::optional<ElementType> storage_class_type(const std::string& class_name) {
  static const struct {
    const char* name;
    ElementType type;
  } kTable[] = {
      {"FloatStorage", ElementType::kFloat32},
      {"DoubleStorage", ElementType::kFloat64},
      {"HalfStorage", ElementType::kFloat16},
      {"BFloat16Storage", ElementType::kBFloat16},
      {"LongStorage", ElementType::kInt64},
      {"IntStorage", ElementType::kInt32},
      {"ShortStorage", ElementType::kInt16},
      {"CharStorage", ElementType::kInt8},
      {"ByteStorage", ElementType::kUInt8},
      {"BoolStorage", ElementType::kBool},
      {"ComplexFloatStorage", ElementType::kComplex64},
      {"ComplexDoubleStorage", ElementType::kComplex128},
  };
  for (const auto& entry : kTable) {
    if (class_name == entry.name) return entry.type;
  }
  return std::nullopt;
}

std::optional<ElementType> safetensors_dtype(const std::string& dtype) {
  static const struct {
    const char* name;
    ElementType type;
  } kTable[] = {
      {"BOOL", ElementType::kBool},     {"U8", ElementType::kUInt8},
      {"I8", ElementType::kInt8},       {"I16", ElementType::kInt16},
      {"U16", ElementType::kUInt16},    {"F16", ElementType::kFloat16},
      {"BF16", ElementType::kBFloat16}, {"I32", ElementType::kInt32},
      {"U32", ElementType::kUInt32},    {"F32", ElementType::kFloat32},
      {"F64", ElementType::kFloat64},   {"I64", ElementType::kInt64},
      {"U64", ElementType::kUInt64},    {"C64", ElementType::kComplex64},
  };
  for (const auto& entry : kTable) {
    if (dtype == entry.name) return entry.type;
  }
  return std::nullopt;
}

void decode_element(const uint8_t* bytes, ElementType type, double* out) {
  switch (type) {
    case ElementType::kFloat16:
      out[0] = half_to_double(static_cast<uint16_t>(load_le(bytes, 2)));
      return;
    case ElementType::kBFloat16:  // the upper half of a float32
      out[0] = bits_to_float(static_cast<uint32_t>(load_le(bytes, 2)) << 16);
      return;
    case ElementType::kFloat32:
      out[0] = bits_to_float(static_cast<uint32_t>(load_le(bytes, 4)));
      return;
    case ElementType::kFloat64:
      out[0] = bits_to_double(load_le(bytes, 8));
      return;
    case ElementType::kInt8:
      out[0] = static_cast<int8_t>(bytes[0]);
      return;
    case ElementType::kUInt8:
      out[0] = bytes[0];
      return;
    case ElementType::kBool:
      out[0] = bytes[0] != 0 ? 1.0 : 0.0;
      return;
    case ElementType::kInt16:
      out[0] = static_cast<int16_t>(load_le(bytes, 2));
      return;
    case ElementType::kUInt16:
      out[0] = static_cast<double>(load_le(bytes, 2));
      return;
    case ElementType::kInt32:
      out[0] = static_cast<int32_t>(load_le(bytes, 4));
      return;
    case ElementType::kUInt32:
      out[0] = static_cast<double>(load_le(bytes, 4));
      return;
    case ElementType::kInt64:
      out[0] = static_cast<double>(static_cast<int64_t>(load_le(bytes, 8)));
      return;
    case ElementType::kUInt64:
      out[0] = static_cast<double>(load_le(bytes, 8));
      return;
    case ElementType::kComplex64:
      out[0] = bits_to_float(static_cast<uint32_t>(load_le(bytes, 4)));
      out[1] = bits_to_float(static_cast<uint32_t>(load_le(bytes + 4, 4)));
      return;
    case ElementType::kComplex128:
      out[0] = bits_to_double(load_le(bytes, 8));
      out[1] = bits_to_double(load_le(bytes + 8, 8));
      return;
  }
}

}  // namespace flipnet::tools

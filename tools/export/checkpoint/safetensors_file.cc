#include "tools/export/checkpoint/safetensors_file.h"

#include <algorithm>

#include "tools/common/printable_text.h"
#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/checkpoint_limits.h"
#include "tools/export/checkpoint/element_type.h"
#include "tools/export/checkpoint/safetensors_header.h"
#include "tools/export/checkpoint/tensor_shape.h"

namespace flipnet::tools {
namespace {

constexpr uint64_t kMaxHeaderBytes = 100'000'000;  // the reference implementation's limit

struct Entry {
  std::string name;
  ElementType type;
  std::vector<int64_t> shape;
  uint64_t begin = 0;
  uint64_t end = 0;
};

[[noreturn]] void info_shape_error(const std::string& place) {
  throw ToolError(place + ": 'shape' holds something other than a non-negative integer");
}

Entry parse_entry(const HeaderEntry& info, const std::string& where) {
  const std::string place = where + ": tensor '" + printable(info.name) + "'";
  if (!info.is_object) throw ToolError(place + ": header entry is not an object");
  Entry entry;
  entry.name = info.name;

  if (!info.dtype.present || !info.dtype.is_string) {
    throw ToolError(place + ": 'dtype' is missing or not a string");
  }
  const std::string& dtype_name = info.dtype.text;
  const std::optional<ElementType> type = safetensors_dtype(dtype_name);
  if (!type) {
    const bool low_precision = dtype_name.rfind("F8", 0) == 0 || dtype_name.rfind("F6", 0) == 0 ||
                               dtype_name.rfind("F4", 0) == 0;
    throw ToolError(place + ": dtype '" + printable(dtype_name) + "' is " +
                    (low_precision ? "a sub-16-bit float, which is not supported; convert to F32"
                                   : "not a safetensors dtype") +
                    " (supported: BOOL U8 I8 I16 U16 F16 BF16 I32 U32 F32 F64 I64 U64 C64)");
  }
  entry.type = *type;

  if (!info.shape.present || !info.shape.is_array) {
    throw ToolError(place + ": 'shape' is missing or not an array");
  }
  for (const uint64_t dim : info.shape.numbers) {
    if (dim > static_cast<uint64_t>(INT64_MAX)) info_shape_error(place);
    entry.shape.push_back(static_cast<int64_t>(dim));
  }
  if (info.shape.array_holds_other) info_shape_error(place);

  const HeaderField& offsets = info.data_offsets;
  if (!offsets.present || !offsets.is_array || offsets.array_holds_other ||
      offsets.numbers.size() != 2) {
    throw ToolError(place +
                    ": 'data_offsets' is missing or not [BEGIN, END] of non-negative "
                    "integers");
  }
  entry.begin = offsets.numbers[0];
  entry.end = offsets.numbers[1];
  if (entry.end < entry.begin) throw ToolError(place + ": data_offsets END is before BEGIN");

  const std::optional<int64_t> count = checked_element_count(entry.shape);
  if (!count) {
    throw ToolError(place + ": shape " + shape_to_string(entry.shape) + " has more than " +
                    std::to_string(kMaxTensorElements) + " elements");
  }
  const uint64_t expected = static_cast<uint64_t>(*count) * element_size(entry.type);
  if (entry.end - entry.begin != expected) {
    throw ToolError(place + ": data_offsets [" + std::to_string(entry.begin) + ", " +
                    std::to_string(entry.end) + "] span " +
                    std::to_string(entry.end - entry.begin) + " bytes, but " + dtype_name + " " +
                    shape_to_string(entry.shape) + " needs " + std::to_string(expected));
  }
  return entry;
}

void check_metadata(const SafetensorsHeader& header, const std::string& where) {
  if (!header.metadata_is_object) throw ToolError(where + ": __metadata__ is not an object");
  if (header.metadata_non_string) {
    throw ToolError(where + ": __metadata__ value '" + printable(*header.metadata_non_string) +
                    "' is not a string");
  }
}

}  // namespace

TensorMap read_safetensors(const std::vector<uint8_t>& bytes, const std::string& display_name) {
  const std::string& where = display_name;
  if (bytes.size() < 8) {
    throw ToolError(where + ": " + std::to_string(bytes.size()) +
                    " bytes, too short for a safetensors header length");
  }
  uint64_t header_size = 0;
  for (int i = 0; i < 8; ++i) header_size |= static_cast<uint64_t>(bytes[i]) << (8 * i);
  if (header_size > kMaxHeaderBytes) {
    throw ToolError(where + ": header length " + std::to_string(header_size) +
                    " exceeds the safetensors limit of 100000000 bytes");
  }
  if (header_size > bytes.size() - 8) {
    throw ToolError(where + ": header length " + std::to_string(header_size) + " runs past the " +
                    std::to_string(bytes.size()) + "-byte file");
  }
  const char* header_begin = reinterpret_cast<const char*>(bytes.data()) + 8;
  if (header_size == 0 || header_begin[0] != '{') {
    throw ToolError(where + ": header does not start with '{'");
  }
  const SafetensorsHeader header =
      parse_safetensors_header(header_begin, header_begin + header_size, where);

  // In name order, __metadata__ in its place, so the first defect named is the same every time.
  std::vector<Entry> entries;
  bool metadata_checked = !header.has_metadata;
  for (const HeaderEntry& info : header.entries) {
    if (!metadata_checked && info.name > "__metadata__") {
      check_metadata(header, where);
      metadata_checked = true;
    }
    entries.push_back(parse_entry(info, where));
  }
  if (!metadata_checked) check_metadata(header, where);

  // Tensors must tile the buffer: in offset order, first BEGIN 0, each BEGIN = previous END.
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.begin != b.begin ? a.begin < b.begin : a.end < b.end;
  });
  uint64_t expected_begin = 0;
  for (const Entry& entry : entries) {
    if (entry.begin != expected_begin) {
      throw ToolError(where + ": tensor '" + printable(entry.name) + "' data_offsets [" +
                      std::to_string(entry.begin) + ", " + std::to_string(entry.end) + "] " +
                      (entry.begin < expected_begin ? "overlap" : "leave a gap after") +
                      " the previous tensor, which ends at " + std::to_string(expected_begin));
    }
    expected_begin = entry.end;
  }
  const uint64_t buffer_size = bytes.size() - 8 - header_size;
  if (expected_begin != buffer_size) {
    throw ToolError(where + ": the tensors cover " + std::to_string(expected_begin) +
                    " bytes of a " + std::to_string(buffer_size) + "-byte data buffer" +
                    (expected_begin < buffer_size ? " (trailing bytes)" : " (file is truncated)"));
  }

  // Every element becomes a double: their total is bounded before any is decoded.
  ElementBudget budget(where);
  for (const Entry& entry : entries)
    budget.add(static_cast<int64_t>((entry.end - entry.begin) / element_size(entry.type) *
                                    element_parts(entry.type)));

  const uint8_t* buffer = bytes.data() + 8 + header_size;
  TensorMap tensors;
  for (const Entry& entry : entries) {
    Tensor tensor;
    tensor.shape = entry.shape;
    tensor.source_dtype = element_type_name(entry.type);
    const size_t parts = element_parts(entry.type);
    const size_t element_bytes = element_size(entry.type);
    const size_t count = static_cast<size_t>(entry.end - entry.begin) / element_bytes;
    if (parts == 2) tensor.shape.push_back(2);  // complex as (..., 2): re, im
    tensor.values.resize(count * parts);
    for (size_t i = 0; i < count; ++i) {
      decode_element(buffer + entry.begin + i * element_bytes, entry.type,
                     tensor.values.data() + i * parts);
    }
    tensors.emplace(entry.name, std::move(tensor));
  }
  return tensors;
}

}  // namespace flipnet::tools

// The JSON header of a safetensors file, read in one streaming pass (nlohmann's SAX interface):
// no document tree is built, so memory follows the tensors listed, not the JSON's shape, and
// nesting deeper than the format needs is refused as it is met.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flipnet::tools {

// Nesting depth of the header: the format needs 3 (the header, an entry, its shape); the rest is
// room for fields a future writer may add to an entry.
inline constexpr size_t kMaxSafetensorsHeaderDepth = 16;

// Keys of one entry or of __metadata__, each kept to catch a repeat: an entry has 3, the metadata
// writers store (format, a few training notes) under ten.
inline constexpr size_t kMaxHeaderObjectKeys = 4096;

// One JSON value of an entry's field as the header spelled it, checked later by the reader.
struct HeaderField {
  bool present = false;
  bool is_string = false;
  bool is_array = false;
  std::string text;                // a string's value
  std::vector<uint64_t> numbers;   // an array's non-negative integers
  bool array_holds_other = false;  // an array item that is not a non-negative integer
};

struct HeaderEntry {
  std::string name;
  bool is_object = false;
  HeaderField dtype, shape, data_offsets;
};

struct SafetensorsHeader {
  std::vector<HeaderEntry> entries;  // sorted by name
  bool has_metadata = false;
  bool metadata_is_object = false;
  std::optional<std::string> metadata_non_string;  // the first key (by name) of a non-str value
};

// Parses [first, last), which starts with '{'. Throws ToolError "WHERE: ..." for invalid JSON, a
// key repeated in the header, an entry or __metadata__ (inside values that are ignored repeats
// are not looked for), more than kMaxHeaderObjectKeys keys in an entry or __metadata__, more than
// kMaxCheckpointTensors entries, a shape of more than kMaxTensorRank dimensions, or nesting beyond
// kMaxSafetensorsHeaderDepth.
SafetensorsHeader parse_safetensors_header(const char* first, const char* last,
                                           const std::string& where);

}  // namespace flipnet::tools

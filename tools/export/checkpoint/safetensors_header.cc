#include "tools/export/checkpoint/safetensors_header.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "tools/common/printable_text.h"
#include "tools/common/tool_error.h"
#include "tools/export/checkpoint/checkpoint_limits.h"

namespace flipnet::tools {
namespace {

using nlohmann::json;

// What the open container is, and so what its values mean.
enum class Role { kTop, kEntry, kMetadata, kNumbers, kSkipped };

// What the value after the last key (in an object) or the next item (in an array) is.
enum class Slot { kEntry, kMetadata, kMetadataItem, kField, kNumber, kIgnored };

struct Frame {
  Role role;
  std::set<std::string> keys;  // objects: the keys seen, for repeats
  Slot next = Slot::kIgnored;  // objects: set by each key
  HeaderField* field = nullptr;
};

class HeaderReader final : public nlohmann::json_sax<json> {
 public:
  explicit HeaderReader(const std::string& where) : where_(where) {}

  SafetensorsHeader take() { return std::move(header_); }
  const std::string& error() const { return error_; }

  bool null() override { return scalar(false); }
  bool boolean(bool) override { return scalar(false); }
  bool number_integer(number_integer_t) override { return scalar(false); }
  bool number_unsigned(number_unsigned_t value) override {
    if (!frames_.empty() && frames_.back().role == Role::kNumbers) {
      HeaderField& f = *frames_.back().field;
      if (&f == &current_entry().shape && f.numbers.size() == kMaxTensorRank) {
        throw ToolError(where_ + ": tensor '" + printable(current_entry().name) +
                        "': 'shape' has more than " + std::to_string(kMaxTensorRank) +
                        " dimensions; the limit is " + std::to_string(kMaxTensorRank));
      }
      if (f.numbers.size() < kMaxTensorRank) f.numbers.push_back(value);
      return true;
    }
    return scalar(false);
  }
  bool number_float(number_float_t, const string_t&) override { return scalar(false); }
  bool binary(binary_t&) override { return scalar(false); }
  bool string(string_t& value) override {
    if (slot() == Slot::kField) {
      HeaderField& f = *frames_.back().field;
      f.present = f.is_string = true;
      f.text = std::move(value);
      return true;
    }
    return scalar(true);
  }

  bool start_object(std::size_t) override { return open(true); }
  bool start_array(std::size_t) override { return open(false); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& name) override {
    Frame& frame = frames_.back();
    // Inside an ignored value a repeat changes nothing read, so only meaningful keys are kept.
    if (frame.role == Role::kSkipped) return true;
    if (frame.role != Role::kTop && frame.keys.size() == kMaxHeaderObjectKeys) {
      throw ToolError(
          where_ + ": header object '" +
          printable(frame.role == Role::kMetadata ? "__metadata__" : current_entry().name) +
          "' has more than " + std::to_string(kMaxHeaderObjectKeys) + " keys; the limit is " +
          std::to_string(kMaxHeaderObjectKeys));
    }
    if (!frame.keys.insert(name).second)
      throw ToolError(where_ + ": header has the key '" + printable(name) + "' twice");
    frame.field = nullptr;
    switch (frame.role) {
      case Role::kTop:
        if (name == "__metadata__") {
          header_.has_metadata = true;
          frame.next = Slot::kMetadata;
          break;
        }
        if (header_.entries.size() == kMaxCheckpointTensors)
          throw ToolError(where_ + ": header lists more than " +
                          std::to_string(kMaxCheckpointTensors) + " tensors; the limit is " +
                          std::to_string(kMaxCheckpointTensors));
        check_tensor_name(name, where_ + ": header");
        header_.entries.emplace_back();
        header_.entries.back().name = name;
        frame.next = Slot::kEntry;
        break;
      case Role::kEntry: {
        HeaderEntry& e = current_entry();
        frame.field = name == "dtype"          ? &e.dtype
                      : name == "shape"        ? &e.shape
                      : name == "data_offsets" ? &e.data_offsets
                                               : nullptr;
        frame.next = frame.field != nullptr ? Slot::kField : Slot::kIgnored;
        break;
      }
      case Role::kMetadata:
        metadata_key_ = name;
        frame.next = Slot::kMetadataItem;
        break;
      default:
        frame.next = Slot::kIgnored;
    }
    return true;
  }

  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    error_ = e.what();
    return false;
  }

 private:
  HeaderEntry& current_entry() { return header_.entries.back(); }

  // Where the next value goes, from the innermost container.
  Slot slot() const {
    if (frames_.empty()) return Slot::kIgnored;
    const Frame& frame = frames_.back();
    if (frame.role == Role::kNumbers) return Slot::kNumber;
    if (frame.role == Role::kTop || frame.role == Role::kEntry || frame.role == Role::kMetadata)
      return frame.next;
    return Slot::kIgnored;
  }

  // A value that is not a container; `is_string` for a str.
  bool scalar(bool is_string) {
    switch (slot()) {
      case Slot::kField:
        frames_.back().field->present = true;
        break;
      case Slot::kNumber:
        frames_.back().field->array_holds_other = true;
        break;
      case Slot::kMetadataItem:
        if (!is_string) note_metadata_non_string();
        break;
      default:
        break;
    }
    return true;
  }

  bool open(bool object) {
    if (frames_.size() >= kMaxSafetensorsHeaderDepth) {
      throw ToolError(where_ + ": header nests deeper than " +
                      std::to_string(kMaxSafetensorsHeaderDepth) +
                      " objects and arrays; the "
                      "limit is " +
                      std::to_string(kMaxSafetensorsHeaderDepth));
    }
    Role role = Role::kSkipped;
    HeaderField* field = nullptr;
    if (frames_.empty()) {
      role = object ? Role::kTop : Role::kSkipped;
    } else {
      switch (slot()) {
        case Slot::kEntry:
          if (object) role = Role::kEntry, current_entry().is_object = true;
          break;
        case Slot::kMetadata:
          if (object) role = Role::kMetadata, header_.metadata_is_object = true;
          break;
        case Slot::kMetadataItem:
          note_metadata_non_string();
          break;
        case Slot::kField:
          field = frames_.back().field;
          field->present = true;
          if (!object) role = Role::kNumbers, field->is_array = true;
          break;
        case Slot::kNumber:
          frames_.back().field->array_holds_other = true;
          break;
        default:
          break;
      }
    }
    frames_.push_back(Frame{role, {}, Slot::kIgnored, role == Role::kNumbers ? field : nullptr});
    return true;
  }

  bool close() {
    frames_.pop_back();
    return true;
  }

  void note_metadata_non_string() {
    if (!header_.metadata_non_string || metadata_key_ < *header_.metadata_non_string)
      header_.metadata_non_string = metadata_key_;
  }

  const std::string& where_;
  std::vector<Frame> frames_;
  SafetensorsHeader header_;
  std::string metadata_key_;
  std::string error_;
};

}  // namespace

SafetensorsHeader parse_safetensors_header(const char* first, const char* last,
                                           const std::string& where) {
  HeaderReader reader(where);
  if (!json::sax_parse(first, last, &reader))
    throw ToolError(where + ": header is not valid JSON: " + reader.error());
  SafetensorsHeader header = reader.take();
  std::sort(header.entries.begin(), header.entries.end(),
            [](const HeaderEntry& a, const HeaderEntry& b) { return a.name < b.name; });
  return header;
}

}  // namespace flipnet::tools

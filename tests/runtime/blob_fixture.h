// A known-good blob (the shipped double-integrator model) loaded into aligned memory, with helpers
// to corrupt it field by field and, optionally, re-seal the CRC so checks behind it are reached.
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ports/linux/loaded_policy.h"
#include "runtime/blob_format.h"
#include "runtime/blob_view.h"
#include "runtime/crc32.h"
#include "runtime/model.h"
#include "runtime/policy.h"
#include "runtime/span.h"

namespace flipnet::testing {

class BlobFixture {
 public:
  BlobFixture() {
    std::ifstream in(std::string(FLIPNET_SOURCE_DIR) + "/models/double-integrator/flipnet.flip",
                     std::ios::binary);
    const std::vector<char> file((std::istreambuf_iterator<char>(in)),
                                 std::istreambuf_iterator<char>());
    storage_.resize(file.size() + 64);
    size_ = file.size();
    std::memcpy(data(), file.data(), size_);
  }

  // 16-byte aligned start inside the storage.
  uint8_t* data() {
    const auto address = reinterpret_cast<uintptr_t>(storage_.data());
    return storage_.data() + ((16 - address % 16) % 16);
  }
  size_t size() const { return size_; }
  ByteSpan span() { return ByteSpan(data(), size_); }
  ByteSpan prefix(size_t n) { return ByteSpan(data(), n); }

  uint32_t u32(size_t offset) {
    uint32_t v;
    std::memcpy(&v, data() + offset, 4);
    return v;
  }
  void set_u32(size_t offset, uint32_t value) { std::memcpy(data() + offset, &value, 4); }
  void set_f32(size_t offset, float value) { std::memcpy(data() + offset, &value, 4); }

  // Recomputes the header CRC over the (modified) bytes.
  void reseal() {
    set_u32(blob::kCrcFieldOffset, 0);
    set_u32(blob::kCrcFieldOffset, crc32_update(0, data(), size_));
  }

  // Offset of the section record of `kind`, or 0.
  size_t section_record(blob::SectionKind kind) {
    const uint32_t table = u32(28), count = u32(24);
    for (uint32_t i = 0; i < count; ++i) {
      if (u32(table + i * 16) == static_cast<uint32_t>(kind)) return table + i * 16;
    }
    return 0;
  }
  uint32_t section_offset(blob::SectionKind kind) { return u32(section_record(kind) + 4); }
  // Offset of tensor record i.
  size_t tensor_record(uint32_t i) { return section_offset(blob::SectionKind::kTensors) + i * 32; }

 private:
  std::vector<uint8_t> storage_;
  size_t size_ = 0;
};

}  // namespace flipnet::testing

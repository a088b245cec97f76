// The blob mutation of fuzz-blob-structured, for every target that fuzzes blobs: it mutates one
// part of a blob (a section's bytes, the section table, one 32-bit field set to a boundary
// value, or the length), then rewrites the header's blob_bytes and CRC, so the result passes the
// checksum and reaches the checks behind it. One mutation in eight is libFuzzer's own on the raw
// bytes, which keeps the header and CRC checks covered too. Written here because no library knows
// the blob format.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>

#include "runtime/blob_format.h"
#include "runtime/crc32.h"

#include "tests/fuzz/blob_structure_mutation.h"

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

namespace {

using flipnet::blob::Header;
using flipnet::blob::SectionRecord;

struct Region {
  size_t offset = 0;
  size_t bytes = 0;
};

// A region inside [0, size), clamped: a mutated table may point anywhere.
Region clamp(uint64_t offset, uint64_t bytes, size_t size) {
  if (offset >= size) return {};
  return {static_cast<size_t>(offset),
          static_cast<size_t>(std::min<uint64_t>(bytes, size - offset))};
}

Region section_table(const Header& h, size_t size) {
  return clamp(h.section_table_offset, uint64_t{h.section_count} * sizeof(SectionRecord), size);
}

Region random_section(const uint8_t* data, const Header& h, size_t size, std::minstd_rand& rng) {
  const Region table = section_table(h, size);
  const size_t records = table.bytes / sizeof(SectionRecord);
  if (records == 0) return {};
  SectionRecord record;
  std::memcpy(&record, data + table.offset + (rng() % records) * sizeof(SectionRecord),
              sizeof record);
  return clamp(record.offset, record.bytes, size);
}

// Counts, offsets and sizes go wrong at their edges: these are the values worth trying.
uint32_t boundary_value(size_t size, std::minstd_rand& rng) {
  const uint32_t values[] = {0u,
                             1u,
                             2u,
                             15u,
                             16u,
                             17u,
                             0x7FFFFFFFu,
                             0x80000000u,
                             0xFFFFFFFFu,
                             0xFFFFFFF0u,
                             static_cast<uint32_t>(size),
                             static_cast<uint32_t>(size - 1),
                             static_cast<uint32_t>(rng() % 4096)};
  return values[rng() % (sizeof values / sizeof values[0])];
}

void set_boundary_word(uint8_t* data, Region region, size_t size, std::minstd_rand& rng) {
  if (region.bytes < 4) return;
  const size_t word = region.offset + (rng() % (region.bytes / 4)) * 4;
  if (word == flipnet::blob::kCrcFieldOffset) return;
  const uint32_t value = boundary_value(size, rng);
  std::memcpy(data + word, &value, sizeof value);
}

void mutate_in_place(uint8_t* data, Region region) {
  if (region.bytes > 0) LLVMFuzzerMutate(data + region.offset, region.bytes, region.bytes);
}

// Grows or shrinks the blob by a multiple of the alignment (a section may end at the new end).
size_t resize(uint8_t* data, size_t size, size_t max_size, std::minstd_rand& rng) {
  const size_t step = flipnet::blob::kAlignment * (1 + rng() % 4);
  if (rng() % 2 == 0 && size >= sizeof(Header) + step) return size - step;
  if (size + step > max_size) return size;
  std::memset(data + size, 0, step);
  return size + step;
}

}  // namespace

namespace flipnet::testing {

size_t mutate_blob_structure(uint8_t* data, size_t size, size_t max_size, unsigned int seed) {
  std::minstd_rand rng(seed);
  if (size < sizeof(Header) || rng() % 8 == 0) return LLVMFuzzerMutate(data, size, max_size);
  Header h;
  std::memcpy(&h, data, sizeof h);
  switch (rng() % 5) {
    case 0:
      mutate_in_place(data, random_section(data, h, size, rng));
      break;
    case 1:
      mutate_in_place(data, section_table(h, size));
      break;
    case 2:
      set_boundary_word(data, random_section(data, h, size, rng), size, rng);
      break;
    case 3:
      set_boundary_word(data, rng() % 2 ? section_table(h, size) : Region{0, sizeof(Header)}, size,
                        rng);
      break;
    default:
      size = resize(data, size, max_size, rng);
      break;
  }
  std::memcpy(&h, data, sizeof h);
  h.blob_bytes = static_cast<uint32_t>(size);
  std::memcpy(data, &h, sizeof h);
  const uint32_t crc = flipnet::blob_checksum(data, size);
  std::memcpy(data + flipnet::blob::kCrcFieldOffset, &crc, sizeof crc);
  return size;
}

}  // namespace flipnet::testing

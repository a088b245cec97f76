// libFuzzer's custom mutator for fuzz-replay-cli: an input is a blob, a flags byte and a CSV
// (replay_cli_fuzzer.cc). Half the mutations change the blob by mutate_blob_structure, which keeps
// its CRC valid so that the blob loads and the CSV is read against varied models; the rest change
// the CSV, and one in sixteen the flags byte.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "runtime/blob_format.h"
#include "tests/fuzz/blob_structure_mutation.h"

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size,
                                          unsigned int seed) {
  std::minstd_rand rng(seed);
  size_t blob_size = size;
  if (size >= sizeof(flipnet::blob::Header)) {
    uint32_t declared = 0;
    std::memcpy(&declared, data + offsetof(flipnet::blob::Header, blob_bytes), sizeof declared);
    if (declared < size) blob_size = declared;
  }
  if (blob_size == size) return LLVMFuzzerMutate(data, size, max_size);
  const unsigned choice = rng() % 16;
  if (choice == 0) {
    data[blob_size] = static_cast<uint8_t>(rng());
    return size;
  }
  if (choice < 8) {  // the CSV after the flags byte
    const size_t csv = blob_size + 1;
    if (max_size <= csv) return size;
    return csv + LLVMFuzzerMutate(data + csv, size - csv, max_size - csv);
  }
  const std::vector<uint8_t> tail(data + blob_size, data + size);
  const size_t new_blob = flipnet::testing::mutate_blob_structure(
      data, blob_size, max_size - tail.size(), static_cast<unsigned int>(rng()));
  // The blob mutation set blob_bytes to its new size, so the flags and CSV still follow it.
  std::memcpy(data + new_blob, tail.data(), tail.size());
  return new_blob + tail.size();
}

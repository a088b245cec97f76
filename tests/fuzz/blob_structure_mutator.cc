// libFuzzer's custom mutator for fuzz-blob-structured: every input is one blob, mutated by
// mutate_blob_structure so that it passes the CRC (docs/fuzzing.md says why).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/blob_structure_mutation.h"

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size,
                                          unsigned int seed) {
  return flipnet::testing::mutate_blob_structure(data, size, max_size, seed);
}

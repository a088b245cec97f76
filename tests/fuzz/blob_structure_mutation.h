// A structure-aware mutation of a blob that keeps its CRC valid (blob_structure_mutation.cc); it
// calls libFuzzer's LLVMFuzzerMutate, so only the fuzz build links it.
#pragma once

#include <cstddef>
#include <cstdint>

namespace flipnet::testing {

// Mutates the blob in data[0, size) in place, up to max_size bytes; returns its new size.
size_t mutate_blob_structure(uint8_t* data, size_t size, size_t max_size, unsigned int seed);

}  // namespace flipnet::testing

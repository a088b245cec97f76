// BlobPlan -> the bytes of runtime/blob_format.h: Header, section table (MODEL, LAYERS, TENSORS,
// WEIGHTS, [IO with a CAN binding,] METADATA 0x8001, in that order), each section and every tensor
// at a multiple of 16, zero padding (the blob's end too), CRC-32/ISO-HDLC over the whole blob with
// the crc field read as zero. Reserved fields are zero, so the same plan always gives the same
// bytes.
#pragma once

#include <cstdint>
#include <vector>

#include "tools/export/blob_plan.h"
#include "tools/export/model_spec.h"
#include "tools/export/self_test.h"

namespace flipnet::tools {

std::vector<uint8_t> serialize_blob(const BlobPlan& plan);

// plan_blob + serialize_blob.
std::vector<uint8_t> write_blob(const ModelSpec& spec, const SelfTestVector& self_test);

}  // namespace flipnet::tools

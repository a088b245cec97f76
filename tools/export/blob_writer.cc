#include "tools/export/blob_writer.h"

#include <cstring>

#include "runtime/crc32.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

uint64_t align_up(uint64_t value) {
  return blob::align_to_blob(value);
}

template <typename T>
void put(std::vector<uint8_t>* out, uint64_t offset, const T& value) {
  std::memcpy(out->data() + offset, &value, sizeof value);
}

bool host_is_little_endian() {
  const uint32_t one = 1;
  uint8_t first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

uint32_t checked_u32(uint64_t value) {
  if (value > 0xFFFFFFFFull)
    throw ToolError("the blob would be " + std::to_string(value) +
                    " bytes; the format's 32-bit offsets allow at most 4 GiB");
  return static_cast<uint32_t>(value);
}

}  // namespace

std::vector<uint8_t> serialize_blob(const BlobPlan& plan) {
  if (!host_is_little_endian())
    throw ToolError("the blob format is little-endian; this exporter build runs big-endian");
  // Without a binding the table is exactly the five sections of format 1.0's first blobs.
  const std::vector<uint8_t> io = plan.io ? io_section_bytes(*plan.io) : std::vector<uint8_t>();
  const uint32_t section_count = plan.io ? 6 : 5;
  const uint32_t metadata_slot = section_count - 1;
  blob::SectionRecord sections[6]{};
  uint64_t cursor = sizeof(blob::Header);
  const uint64_t table = align_up(cursor);
  cursor = table + uint64_t{section_count} * sizeof(blob::SectionRecord);

  auto place = [&cursor](blob::SectionRecord* s, blob::SectionKind kind, uint64_t bytes,
                         uint32_t count) {
    cursor = align_up(cursor);
    s->kind = static_cast<uint32_t>(kind);
    s->offset = checked_u32(cursor);
    s->bytes = checked_u32(bytes);
    s->count = count;
    cursor += bytes;
  };
  const auto layer_count = static_cast<uint32_t>(plan.layers.size());
  const auto tensor_count = static_cast<uint32_t>(plan.tensors.size());
  place(&sections[0], blob::SectionKind::kModel, sizeof(blob::ModelRecord), 1);
  place(&sections[1], blob::SectionKind::kLayers, uint64_t{layer_count} * sizeof(blob::LayerRecord),
        layer_count);
  place(&sections[2], blob::SectionKind::kTensors,
        uint64_t{tensor_count} * sizeof(blob::TensorRecord), tensor_count);

  std::vector<blob::TensorRecord> records(tensor_count);
  const uint64_t weights_start = align_up(cursor);
  uint64_t w = weights_start;
  for (uint32_t i = 0; i < tensor_count; ++i) {
    const PlannedTensor& t = plan.tensors[i];
    w = align_up(w);
    blob::TensorRecord& r = records[i];
    r = blob::TensorRecord{};
    r.role = static_cast<uint32_t>(t.role);
    r.network = static_cast<uint32_t>(t.network);
    r.index = t.index;
    r.rows = t.rows;
    r.cols = t.cols;
    r.dtype = static_cast<uint32_t>(t.dtype);
    r.offset = checked_u32(w);
    r.bytes = checked_u32(uint64_t{t.values.size()} * sizeof(float));
    const uint64_t per = t.dtype == blob::DataType::kComplex64 ? 2 : 1;
    if (t.values.size() != uint64_t{t.rows} * t.cols * per)
      throw ToolError("internal error: tensor '" + t.name + "' has the wrong number of values");
    w += r.bytes;
  }
  cursor = weights_start;
  place(&sections[3], blob::SectionKind::kWeights, align_up(w) - weights_start, 0);
  if (plan.io) place(&sections[4], blob::SectionKind::kIo, io.size(), 1);
  place(&sections[metadata_slot], blob::SectionKind::kMetadata, plan.metadata.size(), 0);
  const uint64_t total = align_up(cursor);

  std::vector<uint8_t> out(checked_u32(total), 0);
  blob::Header h{};
  std::memcpy(h.magic, blob::kMagic, sizeof h.magic);
  h.version_major = blob::kVersionMajor;
  h.version_minor = blob::kVersionMinor;
  h.byte_order_mark = blob::kByteOrderMark;
  h.header_bytes = sizeof(blob::Header);
  h.blob_bytes = static_cast<uint32_t>(total);
  h.section_count = section_count;
  h.section_table_offset = static_cast<uint32_t>(table);
  h.crc32 = 0;
  h.flags = 0;
  put(&out, 0, h);
  std::memcpy(out.data() + table, sections, section_count * sizeof(blob::SectionRecord));
  put(&out, sections[0].offset, plan.model);
  if (layer_count > 0)
    std::memcpy(out.data() + sections[1].offset, plan.layers.data(), sections[1].bytes);
  if (tensor_count > 0)
    std::memcpy(out.data() + sections[2].offset, records.data(), sections[2].bytes);
  for (uint32_t i = 0; i < tensor_count; ++i) {
    if (records[i].bytes > 0)
      std::memcpy(out.data() + records[i].offset, plan.tensors[i].values.data(), records[i].bytes);
  }
  if (!plan.metadata.empty())
    std::memcpy(out.data() + sections[metadata_slot].offset, plan.metadata.data(),
                plan.metadata.size());
  if (!io.empty()) std::memcpy(out.data() + sections[4].offset, io.data(), io.size());
  const uint32_t crc = blob_checksum(out.data(), out.size());
  put(&out, blob::kCrcFieldOffset, crc);
  return out;
}

std::vector<uint8_t> write_blob(const ModelSpec& spec, const SelfTestVector& self_test) {
  return serialize_blob(plan_blob(spec, self_test));
}

}  // namespace flipnet::tools

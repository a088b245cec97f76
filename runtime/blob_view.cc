#include "runtime/blob_view.h"

#include <cmath>
#include <cstring>

#include "runtime/crc32.h"

namespace flipnet {
namespace {

constexpr uint32_t kMaxSections = 64;

bool is_aligned(uint64_t value) {
  return value % blob::kAlignment == 0;
}

// [offset, offset + bytes) inside [0, total)? Computed in 64 bits so no sum can wrap.
bool in_bounds(uint64_t offset, uint64_t bytes, uint64_t total) {
  return offset <= total && bytes <= total - offset;
}

bool overlaps(uint64_t a, uint64_t a_bytes, uint64_t b, uint64_t b_bytes) {
  return a < b + b_bytes && b < a + a_bytes;
}

Status check_header(ByteSpan bytes, const blob::Header& h) {
  if (std::memcmp(h.magic, blob::kMagic, sizeof h.magic) != 0)
    return Status::Error(ErrorCode::kBadMagic, "header");
  if (h.byte_order_mark != blob::kByteOrderMark)
    return Status::Error(ErrorCode::kWrongByteOrder, "header");
  if (h.version_major != blob::kVersionMajor)
    return Status::Error(ErrorCode::kUnsupportedVersion, "header major version", h.version_major);
  if (h.header_bytes != sizeof(blob::Header))
    return Status::Error(ErrorCode::kSizeMismatch, "header size");
  if (h.blob_bytes > bytes.size) return Status::Error(ErrorCode::kBlobTooSmall, "header blob size");
  if (h.blob_bytes != bytes.size)
    return Status::Error(ErrorCode::kSizeMismatch, "header blob size");
  if (h.flags != 0) return Status::Error(ErrorCode::kUnknownEnumValue, "header flags");
  for (uint8_t b : h.reserved) {
    if (b != 0) return Status::Error(ErrorCode::kUnknownEnumValue, "header reserved bytes");
  }
  if (blob_checksum(bytes.data, bytes.size) != h.crc32)
    return Status::Error(ErrorCode::kCrcMismatch, "whole blob");
  return Status::Ok();
}

bool is_known_kind(uint32_t kind) {
  switch (static_cast<blob::SectionKind>(kind)) {
    case blob::SectionKind::kModel:
    case blob::SectionKind::kLayers:
    case blob::SectionKind::kTensors:
    case blob::SectionKind::kWeights:
    case blob::SectionKind::kIo:
    case blob::SectionKind::kMetadata:
      return true;
  }
  return false;
}

uint32_t element_bytes(uint32_t dtype) {
  switch (static_cast<blob::DataType>(dtype)) {
    case blob::DataType::kFloat32:
      return 4;
    case blob::DataType::kComplex64:
      return 8;
  }
  return 0;
}

Status check_tensor(const blob::TensorRecord& t, uint32_t i, const blob::SectionRecord& weights,
                    const uint8_t* base) {
  const uint32_t element = element_bytes(t.dtype);
  if (element == 0) return Status::Error(ErrorCode::kUnknownEnumValue, "tensor dtype", i);
  const uint64_t expected = uint64_t{t.rows} * t.cols * element;
  if (expected != t.bytes) return Status::Error(ErrorCode::kSizeMismatch, "tensor bytes", i);
  if (!is_aligned(t.offset)) return Status::Error(ErrorCode::kTensorMisaligned, "tensor", i);
  if (t.offset < weights.offset || !in_bounds(t.offset - weights.offset, t.bytes, weights.bytes))
    return Status::Error(ErrorCode::kTensorOutOfBounds, "tensor", i);
  // cppcheck-suppress invalidPointerCast ; in place: IEEE-754 binary32 (docs/blob-format.md)
  const float* values = reinterpret_cast<const float*>(base + t.offset);
  const uint64_t floats = t.bytes / sizeof(float);
  for (uint64_t k = 0; k < floats; ++k) {
    if (!std::isfinite(values[k])) return Status::Error(ErrorCode::kNonFiniteWeight, "tensor", i);
  }
  return Status::Ok();
}

}  // namespace

Status BlobView::open(ByteSpan bytes, BlobView* out) {
  if (out == nullptr) return Status::Error(ErrorCode::kBadArgument, "BlobView::open output");
  *out = BlobView();
  // Magic first, so that a file which is no blob at all is called that, not "truncated".
  if (bytes.data == nullptr || bytes.size < sizeof blob::kMagic ||
      std::memcmp(bytes.data, blob::kMagic, sizeof blob::kMagic) != 0)
    return Status::Error(ErrorCode::kBadMagic, "header");
  if (bytes.size < sizeof(blob::Header)) return Status::Error(ErrorCode::kBlobTooSmall, "header");
  if (reinterpret_cast<uintptr_t>(bytes.data) % blob::kBlobAlignment != 0)
    return Status::Error(ErrorCode::kBlobMisaligned, "blob start");
  const auto& h = *reinterpret_cast<const blob::Header*>(bytes.data);
  FLIPNET_RETURN_IF_ERROR(check_header(bytes, h));

  const uint64_t table_bytes = uint64_t{h.section_count} * sizeof(blob::SectionRecord);
  if (h.section_count == 0 || h.section_count > kMaxSections)
    return Status::Error(ErrorCode::kBadDimension, "section count", h.section_count);
  if (!is_aligned(h.section_table_offset))
    return Status::Error(ErrorCode::kSectionMisaligned, "section table");
  if (h.section_table_offset < sizeof(blob::Header) ||
      !in_bounds(h.section_table_offset, table_bytes, bytes.size))
    return Status::Error(ErrorCode::kSectionOutOfBounds, "section table");
  const auto* sections =
      reinterpret_cast<const blob::SectionRecord*>(bytes.data + h.section_table_offset);

  const blob::SectionRecord* found[6] = {};  // by kind 1..5, and metadata
  for (uint32_t i = 0; i < h.section_count; ++i) {
    const blob::SectionRecord& s = sections[i];
    if (!is_aligned(s.offset)) return Status::Error(ErrorCode::kSectionMisaligned, "section", i);
    if (s.offset < sizeof(blob::Header) || !in_bounds(s.offset, s.bytes, bytes.size))
      return Status::Error(ErrorCode::kSectionOutOfBounds, "section", i);
    if (overlaps(s.offset, s.bytes, h.section_table_offset, table_bytes))
      return Status::Error(ErrorCode::kSectionOverlap, "section and section table", i);
    for (uint32_t j = 0; j < i; ++j) {
      if (overlaps(s.offset, s.bytes, sections[j].offset, sections[j].bytes))
        return Status::Error(ErrorCode::kSectionOverlap, "section", i);
    }
    if (!is_known_kind(s.kind)) {
      if ((s.kind & blob::kOptionalSectionBit) != 0) continue;  // a newer optional section
      return Status::Error(ErrorCode::kUnknownSection, "section", i);
    }
    const uint32_t slot =
        s.kind == static_cast<uint32_t>(blob::SectionKind::kMetadata) ? 0 : s.kind;
    if (found[slot] != nullptr) return Status::Error(ErrorCode::kSectionDuplicate, "section", i);
    found[slot] = &s;
  }

  const auto* model = found[static_cast<uint32_t>(blob::SectionKind::kModel)];
  const auto* layers = found[static_cast<uint32_t>(blob::SectionKind::kLayers)];
  const auto* tensors = found[static_cast<uint32_t>(blob::SectionKind::kTensors)];
  const auto* weights = found[static_cast<uint32_t>(blob::SectionKind::kWeights)];
  if (model == nullptr) return Status::Error(ErrorCode::kSectionMissing, "model section");
  if (layers == nullptr) return Status::Error(ErrorCode::kSectionMissing, "layers section");
  if (tensors == nullptr) return Status::Error(ErrorCode::kSectionMissing, "tensors section");
  if (weights == nullptr) return Status::Error(ErrorCode::kSectionMissing, "weights section");
  if (model->bytes != sizeof(blob::ModelRecord) || model->count != 1)
    return Status::Error(ErrorCode::kSizeMismatch, "model section");
  if (weights->count != 0) return Status::Error(ErrorCode::kSizeMismatch, "weights section count");
  if (layers->count > 2 * blob::kMaxLayers)
    return Status::Error(ErrorCode::kTooManyLayers, "layers section", layers->count);
  if (tensors->count > blob::kMaxTensors)
    return Status::Error(ErrorCode::kBadDimension, "tensor count", tensors->count);
  if (uint64_t{layers->count} * sizeof(blob::LayerRecord) != layers->bytes)
    return Status::Error(ErrorCode::kSizeMismatch, "layers section");
  if (uint64_t{tensors->count} * sizeof(blob::TensorRecord) != tensors->bytes)
    return Status::Error(ErrorCode::kSizeMismatch, "tensors section");

  const auto* tensor_records =
      reinterpret_cast<const blob::TensorRecord*>(bytes.data + tensors->offset);
  for (uint32_t i = 0; i < tensors->count; ++i) {
    FLIPNET_RETURN_IF_ERROR(check_tensor(tensor_records[i], i, *weights, bytes.data));
  }

  out->bytes_ = bytes;
  out->header_ = &h;
  out->model_ = reinterpret_cast<const blob::ModelRecord*>(bytes.data + model->offset);
  out->layers_ = reinterpret_cast<const blob::LayerRecord*>(bytes.data + layers->offset);
  out->layer_count_ = layers->count;
  out->tensors_ = tensor_records;
  out->tensor_count_ = tensors->count;
  if (const auto* io = found[static_cast<uint32_t>(blob::SectionKind::kIo)]) {
    out->io_ = ByteSpan(bytes.data + io->offset, io->bytes);  // prepare_io_binding checks it
    out->io_count_ = io->count;
    out->has_io_ = true;
  }
  if (const auto* meta = found[0]) {
    out->metadata_ =
        Span<const char>(reinterpret_cast<const char*>(bytes.data + meta->offset), meta->bytes);
  }
  return Status::Ok();
}

TensorView BlobView::tensor(uint32_t i) const {
  TensorView v;
  if (i >= tensor_count_) return v;
  v.record = &tensors_[i];
  // cppcheck-suppress invalidPointerCast ; in place: IEEE-754 binary32 (docs/blob-format.md)
  v.data = reinterpret_cast<const float*>(bytes_.data + v.record->offset);
  v.rows = v.record->rows;
  v.cols = v.record->cols;
  return v;
}

TensorView BlobView::find(blob::TensorRole role, blob::Network network, uint32_t index) const {
  for (uint32_t i = 0; i < tensor_count_; ++i) {
    const blob::TensorRecord& t = tensors_[i];
    if (t.role == static_cast<uint32_t>(role) && t.network == static_cast<uint32_t>(network) &&
        t.index == index)
      return tensor(i);
  }
  return TensorView();
}

}  // namespace flipnet

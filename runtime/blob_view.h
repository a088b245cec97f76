// Bytes -> BlobView: checks a blob's container (magic, version, byte order, sizes, CRC, section
// table, tensor directory bounds and alignment, every weight finite) and gives typed, zero-copy
// access to its records. It checks no model semantics; Model does that.
#pragma once

#include <cstdint>

#include "runtime/blob_format.h"
#include "runtime/span.h"
#include "runtime/status.h"

namespace flipnet {

struct TensorView {
  const blob::TensorRecord* record = nullptr;
  const float* data = nullptr;  // rows*cols floats, or rows*cols (re, im) pairs for complex
  uint32_t rows = 0;
  uint32_t cols = 0;
};

class BlobView {
 public:
  // Validates `bytes` (which must stay alive and unchanged while the view is used).
  static Status open(ByteSpan bytes, BlobView* out);

  const blob::Header& header() const { return *header_; }
  const blob::ModelRecord& model() const { return *model_; }
  uint32_t layer_count() const { return layer_count_; }
  const blob::LayerRecord& layer(uint32_t i) const { return layers_[i]; }
  uint32_t tensor_count() const { return tensor_count_; }
  TensorView tensor(uint32_t i) const;
  // The tensor with this role (and network/index for layer tensors); record null if absent.
  TensorView find(blob::TensorRole role, blob::Network network = blob::Network::kPolicy,
                  uint32_t index = 0) const;
  // Metadata text ("key=value\n" lines), empty if the blob has none. Not NUL-terminated.
  Span<const char> metadata() const { return metadata_; }
  ByteSpan bytes() const { return bytes_; }
  // The CAN binding section (kIo) as bytes, empty if the blob has none; runtime/can/io_binding.h
  // validates and reads it. io_count() is its section record's count field. has_io_section()
  // tells a present but empty section from none: every loader validates a present one.
  ByteSpan io_section() const { return io_; }
  uint32_t io_count() const { return io_count_; }
  bool has_io_section() const { return has_io_; }

 private:
  ByteSpan bytes_;
  const blob::Header* header_ = nullptr;
  const blob::ModelRecord* model_ = nullptr;
  const blob::LayerRecord* layers_ = nullptr;
  uint32_t layer_count_ = 0;
  const blob::TensorRecord* tensors_ = nullptr;
  uint32_t tensor_count_ = 0;
  Span<const char> metadata_;
  ByteSpan io_;
  uint32_t io_count_ = 0;
  bool has_io_ = false;
};

}  // namespace flipnet

// The writer's bytes follow runtime/blob_format.h: sizes, 16-byte alignment, CRC over the whole
// blob with the crc field as zero, zeroed reserved fields; equal inputs give equal bytes; the
// runtime's BlobView and prepare_model accept them.
#include <catch2/catch.hpp>

#include <cstring>

#include "runtime/blob_view.h"
#include "runtime/crc32.h"
#include "runtime/model.h"
#include "tests/support/test_models.h"
#include "tools/common/aligned_bytes.h"
#include "tools/export/batch_norm_fold.h"
#include "tools/export/exporter.h"

namespace flipnet::tools {
namespace {

using testing::Rng;
using testing::TestNorm;

template <typename T>
T read(const std::vector<uint8_t>& b, size_t offset) {
  T value;
  std::memcpy(&value, b.data() + offset, sizeof value);
  return value;
}

ExportResult flipnet_export(uint64_t seed, TestNorm norm = TestNorm::kLayer) {
  Rng rng(seed);
  ExportOptions o;
  o.activation = blob::Activation::kSilu;
  return export_from_source(
      testing::source_of(testing::flipnet_tensors(5, 6, {12, 12}, 2, true, norm, rng)), o);
}

TEST_CASE("header, section table and tensor directory are laid out as blob_format.h says") {
  const std::vector<uint8_t> b = flipnet_export(31).blob;
  const auto h = read<blob::Header>(b, 0);
  CHECK(std::memcmp(h.magic, blob::kMagic, 8) == 0);
  CHECK(h.version_major == blob::kVersionMajor);
  CHECK(h.byte_order_mark == blob::kByteOrderMark);
  CHECK(h.header_bytes == sizeof(blob::Header));
  CHECK(h.blob_bytes == b.size());
  CHECK(b.size() % blob::kAlignment == 0);
  CHECK(h.section_count == 5);
  CHECK(h.flags == 0);
  for (uint8_t r : h.reserved) CHECK(r == 0);

  const uint32_t kinds[] = {1, 2, 3, 4, 0x8001};
  uint64_t previous_end = h.section_table_offset + 5 * sizeof(blob::SectionRecord);
  blob::SectionRecord s[5];
  for (uint32_t i = 0; i < 5; ++i) {
    s[i] = read<blob::SectionRecord>(b, h.section_table_offset + i * sizeof(blob::SectionRecord));
    CHECK(s[i].kind == kinds[i]);
    CHECK(s[i].offset % blob::kAlignment == 0);
    CHECK(s[i].offset >= previous_end);
    CHECK(s[i].offset + s[i].bytes <= b.size());
    previous_end = s[i].offset + s[i].bytes;
  }
  CHECK(s[0].bytes == sizeof(blob::ModelRecord));
  CHECK(s[0].count == 1);
  CHECK(s[1].bytes == s[1].count * sizeof(blob::LayerRecord));
  CHECK(s[1].count == 3);
  CHECK(s[2].bytes == s[2].count * sizeof(blob::TensorRecord));
  const auto m = read<blob::ModelRecord>(b, s[0].offset);
  CHECK(m.architecture == static_cast<uint32_t>(blob::Architecture::kFlipNet));
  CHECK(m.obs_len == 5);
  CHECK(m.input_norm == static_cast<uint32_t>(blob::InputNorm::kLayerNorm));
  CHECK(m.norm_eps == 1e-5f);
  CHECK(m.self_test_tolerance == 1e-4f);
  for (uint32_t r : m.reserved) CHECK(r == 0);
  for (uint32_t i = 0; i < s[2].count; ++i) {
    const auto t = read<blob::TensorRecord>(b, s[2].offset + i * sizeof(blob::TensorRecord));
    CHECK(t.offset % blob::kAlignment == 0);
    CHECK(t.offset >= s[3].offset);
    CHECK(t.offset + t.bytes <= s[3].offset + s[3].bytes);
    CHECK(t.bytes == t.rows * t.cols * (t.dtype == 2 ? 8u : 4u));
  }
}

TEST_CASE("the CRC covers every byte with the crc field read as zero") {
  std::vector<uint8_t> b = flipnet_export(32).blob;
  const uint32_t stored = read<uint32_t>(b, blob::kCrcFieldOffset);
  std::memset(b.data() + blob::kCrcFieldOffset, 0, 4);
  CHECK(crc32_update(0, b.data(), b.size()) == stored);
  std::memcpy(b.data() + blob::kCrcFieldOffset, &stored, 4);
  b[b.size() / 2] ^= 0x01;
  AlignedBytes corrupted(b);
  BlobView view;
  CHECK(BlobView::open(corrupted.span(), &view).code == ErrorCode::kCrcMismatch);
}

TEST_CASE("exporting the same checkpoint twice gives the same bytes: other weights do not") {
  CHECK(flipnet_export(33).blob == flipnet_export(33).blob);
  CHECK(flipnet_export(33).blob != flipnet_export(34).blob);
}

TEST_CASE("metadata names the exporter, the source and the flags, without a timestamp") {
  const std::vector<uint8_t> b = flipnet_export(35).blob;
  AlignedBytes aligned(b);
  BlobView view;
  REQUIRE(BlobView::open(aligned.span(), &view).ok());
  const std::string meta(view.metadata().data, view.metadata().size);
  CHECK_THAT(meta, Catch::Matchers::StartsWith("exporter_version=flipnet-export "));
  CHECK_THAT(meta, Catch::Matchers::Contains("\nsource_path=in-memory.safetensors\n"));
  CHECK_THAT(meta, Catch::Matchers::Contains("\nsource_format=safetensors\n"));
  CHECK_THAT(meta, Catch::Matchers::Contains("\nsource_sha256=" + std::string(64, '0') + "\n"));
  CHECK_THAT(meta, Catch::Matchers::Contains("\nsource_architecture=flipnet\n"));
  CHECK_THAT(meta, Catch::Matchers::Contains("\ncreated_by_flags=--activation silu\n"));
}

TEST_CASE("BatchNorm is folded to x * w/sqrt(var+eps) + (b - mean * scale)") {
  const AffineFold f = fold_batch_norm({2.0}, {0.5}, {1.0}, {3.0 - 1e-5}, 1e-5);
  CHECK(f.scale[0] == Approx(2.0 / std::sqrt(3.0)).epsilon(1e-14));
  CHECK(f.shift[0] == Approx(0.5 - 2.0 / std::sqrt(3.0)).epsilon(1e-14));

  const ExportResult r = flipnet_export(36, TestNorm::kBatch);
  AlignedBytes aligned(r.blob);
  BlobView view;
  REQUIRE(BlobView::open(aligned.span(), &view).ok());
  CHECK(view.model().input_norm == static_cast<uint32_t>(blob::InputNorm::kAffine));
  const TensorView scale = view.find(blob::TensorRole::kNormScale);
  REQUIRE(scale.record != nullptr);
  const ModelSpec& s = r.spec;
  for (uint32_t i = 0; i < s.obs_dim; ++i)
    CHECK(scale.data[i] ==
          static_cast<float>(s.norm_weight[i] / std::sqrt(s.norm_running_var[i] + 1e-5)));
}

TEST_CASE("the runtime's prepare_model accepts the blob and sees the same model") {
  const ExportResult r = flipnet_export(37);
  AlignedBytes aligned(r.blob);
  BlobView view;
  REQUIRE(BlobView::open(aligned.span(), &view).ok());
  Model model;
  REQUIRE(prepare_model(view, &model).ok());
  CHECK(model.obs_dim == 6);
  CHECK(model.action_dim == 2);
  CHECK(model.policy_layer_count == 3);
  CHECK(model.policy_layers[0].activation == blob::Activation::kSilu);
  CHECK(model.policy_layers[2].activation == blob::Activation::kTanh);
  CHECK(model.self_test_input.rows == 5 + 3);
}

}  // namespace
}  // namespace flipnet::tools

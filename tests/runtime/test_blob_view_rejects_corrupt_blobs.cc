// Every container check of BlobView::open, each reached by corrupting one field of a good blob
// (with the CRC re-sealed where the check sits behind it), and blind corruption that must never
// be accepted or crash.
#include <catch2/catch.hpp>

#include <random>

#include "blob_fixture.h"
#include "runtime/blob_view.h"
#include "runtime/model.h"
#include "runtime/policy.h"

using flipnet::BlobView;
using flipnet::ErrorCode;
using flipnet::blob::SectionKind;
using flipnet::testing::BlobFixture;

namespace {
ErrorCode open_code(BlobFixture& f) {
  BlobView view;
  return BlobView::open(f.span(), &view).code;
}
}  // namespace

TEST_CASE("the shipped blob opens, prepares, inits and passes its self-test", "[blob]") {
  BlobFixture f;
  flipnet::linux_port::LoadedPolicy opened;
  REQUIRE(opened.open(f.span()));
  REQUIRE(opened.policy().run_self_test().ok());
}

TEST_CASE("every truncation of a blob is refused", "[blob]") {
  BlobFixture f;
  for (size_t n = 0; n < f.size(); ++n) {
    BlobView view;
    const auto status = BlobView::open(f.prefix(n), &view);
    INFO("prefix " << n);
    REQUIRE_FALSE(status.ok());
    CHECK(status.code == (n < 8 ? ErrorCode::kBadMagic : ErrorCode::kBlobTooSmall));
  }
}

TEST_CASE("any single flipped byte is caught by the CRC", "[blob]") {
  BlobFixture f;
  for (size_t i = 0; i < f.size(); ++i) {
    f.data()[i] ^= 0x5A;
    const ErrorCode code = open_code(f);
    f.data()[i] ^= 0x5A;
    INFO("byte " << i);
    REQUIRE(code != ErrorCode::kOk);
  }
  CHECK(open_code(f) == ErrorCode::kOk);
}

TEST_CASE("each header and section check names its own error", "[blob]") {
  BlobFixture f;
  SECTION("magic") {
    f.data()[0] = 'X';
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kBadMagic);
  }
  SECTION("byte order") {
    f.set_u32(12, 0x0D0C0B0Au);
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kWrongByteOrder);
  }
  SECTION("major version") {
    f.data()[8] = 2;
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kUnsupportedVersion);
  }
  SECTION("blob size field") {
    f.set_u32(20, static_cast<uint32_t>(f.size() - 16));
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kSizeMismatch);
  }
  SECTION("CRC") {
    f.set_u32(32, f.u32(32) ^ 1u);
    CHECK(open_code(f) == ErrorCode::kCrcMismatch);
  }
  SECTION("section out of bounds") {
    f.set_u32(f.section_record(SectionKind::kWeights) + 8, 0x7FFFFFF0u);
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kSectionOutOfBounds);
  }
  SECTION("section misaligned") {
    f.set_u32(f.section_record(SectionKind::kWeights) + 4,
              f.section_offset(SectionKind::kWeights) + 4);
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kSectionMisaligned);
  }
  SECTION("sections overlap") {
    f.set_u32(f.section_record(SectionKind::kLayers) + 4, f.section_offset(SectionKind::kModel));
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kSectionOverlap);
  }
  SECTION("unknown required section kind") {
    f.set_u32(f.section_record(SectionKind::kMetadata), 0x0077u);
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kUnknownSection);
  }
  SECTION("unknown optional section kind is skipped") {
    f.set_u32(f.section_record(SectionKind::kMetadata), 0x8077u);
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kOk);
  }
  SECTION("missing section") {
    f.set_u32(f.section_record(SectionKind::kLayers), 0x8078u);
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kSectionMissing);
  }
  SECTION("tensor outside the weights section") {
    f.set_u32(f.tensor_record(0) + 24, f.section_offset(SectionKind::kModel));
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kTensorOutOfBounds);
  }
  SECTION("tensor misaligned") {
    f.set_u32(f.tensor_record(1) + 24, f.u32(f.tensor_record(1) + 24) + 4);
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kTensorMisaligned);
  }
  SECTION("tensor byte count") {
    f.set_u32(f.tensor_record(1) + 28, f.u32(f.tensor_record(1) + 28) + 4);
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kSizeMismatch);
  }
  SECTION("NaN weight") {
    f.set_f32(f.u32(f.tensor_record(3) + 24) + 40, std::numeric_limits<float>::quiet_NaN());
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kNonFiniteWeight);
  }
  SECTION("infinite weight") {
    f.set_f32(f.u32(f.tensor_record(3) + 24), std::numeric_limits<float>::infinity());
    f.reseal();
    CHECK(open_code(f) == ErrorCode::kNonFiniteWeight);
  }
  SECTION("misaligned blob start") {
    std::vector<uint8_t> copy(f.size() + 17);
    auto* odd = copy.data() + ((16 - reinterpret_cast<uintptr_t>(copy.data()) % 16) % 16) + 1;
    std::memcpy(odd, f.data(), f.size());
    BlobView view;
    CHECK(BlobView::open({odd, f.size()}, &view).code == ErrorCode::kBlobMisaligned);
  }
}

TEST_CASE("re-sealed random corruption is refused or runs, never crashes", "[blob]") {
  // The CRC is recomputed after each mutation, so the structural checks face the mutation.
  BlobFixture good;
  std::mt19937 rng(1234);
  size_t accepted = 0;
  for (int round = 0; round < 4000; ++round) {
    BlobFixture f;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < flips; ++k) {
      const size_t at = rng() % f.size();
      f.data()[at] = static_cast<uint8_t>(rng());
    }
    f.reseal();
    flipnet::linux_port::LoadedPolicy opened;
    if (!opened.open(f.span())) continue;
    float obs[2] = {0.5f, -0.25f}, action[1] = {0};
    for (int s = 0; s < 10; ++s) (void)opened.policy().step({obs, 2}, {action, 1});
    ++accepted;
  }
  // Mutations that hit only weights or metadata are legitimately accepted; most are not.
  CHECK(accepted < 4000);
}

TEST_CASE("step refuses buffers whose lengths are not the model's", "[blob]") {
  BlobFixture f;
  flipnet::linux_port::LoadedPolicy opened;
  REQUIRE(opened.open(f.span()));
  flipnet::Policy fresh;
  float obs[3] = {0.1f, 0.2f, 0.3f}, action[2] = {7.0f, 7.0f};
  CHECK(fresh.step({obs, 2}, {action, 1}).code == ErrorCode::kNotInitialized);
  flipnet::Policy& policy = opened.policy();
  CHECK(policy.step({obs, 3}, {action, 1}).code == ErrorCode::kBadArgument);
  CHECK(policy.step({obs, 2}, {action, 2}).code == ErrorCode::kBadArgument);
  CHECK(policy.step({nullptr, 2}, {action, 1}).code == ErrorCode::kBadArgument);
  CHECK(action[0] == 7.0f);
  obs[1] = std::numeric_limits<float>::quiet_NaN();
  CHECK(policy.step({obs, 2}, {action, 1}).code == ErrorCode::kNonFiniteInput);
  CHECK(policy.steps_since_reset() == 0);
  obs[1] = 0.2f;
  CHECK(policy.step({obs, 2}, {action, 1}).ok());
  CHECK(action[0] != 7.0f);
  const flipnet::MutableByteSpan arena = opened.arena();
  CHECK(fresh.init(opened.model(), {arena.data + 1, arena.size}).code ==
        ErrorCode::kArenaMisaligned);
  CHECK(fresh.init(opened.model(), {arena.data, arena.size - 1}).code == ErrorCode::kArenaTooSmall);
}

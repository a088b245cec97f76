// prepare_model's semantic checks, each reached by editing one record of a good blob and
// re-sealing the CRC: the container is valid, the model it describes is not.
#include <catch2/catch.hpp>

#include "blob_fixture.h"
#include "runtime/blob_view.h"
#include "runtime/model.h"

using flipnet::ErrorCode;
using flipnet::blob::SectionKind;
using flipnet::testing::BlobFixture;

namespace {
ErrorCode prepare_code(BlobFixture& f) {
  f.reseal();
  flipnet::BlobView view;
  const auto opened = flipnet::BlobView::open(f.span(), &view);
  if (!opened.ok()) return opened.code;
  flipnet::Model model;
  return flipnet::prepare_model(view, &model).code;
}
size_t model_field(BlobFixture& f, uint32_t index) {
  return f.section_offset(SectionKind::kModel) + 4 * index;
}
}  // namespace

TEST_CASE("prepare_model refuses records that do not describe one network", "[model]") {
  BlobFixture f;
  SECTION("unknown architecture") {
    f.set_u32(model_field(f, 0), 9);
    CHECK(prepare_code(f) == ErrorCode::kUnknownEnumValue);
  }
  SECTION("obs_dim zero") {
    f.set_u32(model_field(f, 1), 0);
    CHECK(prepare_code(f) == ErrorCode::kBadDimension);
  }
  SECTION("obs_dim disagreeing with the first layer") {
    f.set_u32(model_field(f, 1), 3);
    CHECK(prepare_code(f) == ErrorCode::kShapeMismatch);
  }
  SECTION("window length disagreeing with the spectral kernel") {
    f.set_u32(model_field(f, 2), 9);
    CHECK(prepare_code(f) == ErrorCode::kShapeMismatch);
  }
  SECTION("action_dim disagreeing with the last layer") {
    f.set_u32(model_field(f, 3), 2);
    CHECK(prepare_code(f) == ErrorCode::kShapeMismatch);
  }
  SECTION("FlipNet without a filter") {
    f.set_u32(model_field(f, 4), 0);
    CHECK(prepare_code(f) == ErrorCode::kShapeMismatch);
  }
  SECTION("unknown window order") {
    f.set_u32(model_field(f, 6), 7);
    CHECK(prepare_code(f) == ErrorCode::kUnknownEnumValue);
  }
  SECTION("unknown window padding") {
    f.set_u32(model_field(f, 7), 3);
    CHECK(prepare_code(f) == ErrorCode::kUnknownEnumValue);
  }
  SECTION("short-history padding is a known one") {
    f.set_u32(model_field(f, 7), 2);
    CHECK(prepare_code(f) == ErrorCode::kOk);
  }
  SECTION("limits output map without limits") {
    f.set_u32(model_field(f, 8), 2);
    CHECK(prepare_code(f) == ErrorCode::kTensorMissing);
  }
  SECTION("layer count beyond the records") {
    f.set_u32(model_field(f, 10), 4);
    CHECK(prepare_code(f) == ErrorCode::kShapeMismatch);
  }
  SECTION("unknown activation") {
    f.set_u32(f.section_offset(SectionKind::kLayers) + 16, 99);
    CHECK(prepare_code(f) == ErrorCode::kUnknownEnumValue);
  }
  SECTION("layer chain broken") {
    f.set_u32(f.section_offset(SectionKind::kLayers) + 24 + 8, 63);  // layer 1 inputs
    CHECK(prepare_code(f) == ErrorCode::kShapeMismatch);
  }
  SECTION("duplicate tensor") {
    // Tensor 2 (bias 0) relabelled as weight 0: two weights for layer 0.
    f.set_u32(f.tensor_record(2), 1);
    CHECK(prepare_code(f) == ErrorCode::kTensorDuplicate);
  }
  SECTION("unknown tensor role") {
    f.set_u32(f.tensor_record(2), 77);
    CHECK(prepare_code(f) == ErrorCode::kUnknownEnumValue);
  }
  SECTION("a tensor no layer uses") {
    f.set_u32(f.tensor_record(2) + 8, 5);  // bias of a layer 5 that does not exist
    CHECK(prepare_code(f) != ErrorCode::kOk);
  }
}

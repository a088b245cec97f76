#include "can_binding_fixture.h"

#include <catch2/catch.hpp>
#include <cstring>

#include "runtime/crc32.h"
#include "tests/support/test_models.h"
#include "tools/export/exporter.h"

namespace flipnet::tools::testing {

std::string binding_dbc_path() {
  return std::string(FLIPNET_SOURCE_DIR) + "/tests/export/fixtures/binding.dbc";
}

ExportOptions binding_options() {
  ExportOptions o;
  o.activation = blob::Activation::kRelu;
  o.can.dbc = binding_dbc_path();
  o.can.obs = {"Temperature", "AverageRadius", "WheelRaw"};
  o.can.act = {"Torque", "Steer"};
  o.can.e2e = {"WheelSpeeds:0x1234", "SteerRequest:0x0141:2"};
  return o;
}

std::vector<uint8_t> export_bound_mlp(const ExportOptions& options) {
  Rng rng(7);
  TensorMap map;
  add_linear_chain(&map, "", {3, 8, 2}, rng);
  return export_from_source(source_of(map), options).blob;
}

Status OpenedBinding::open(const std::vector<uint8_t>& blob) {
  bytes = std::make_unique<AlignedBytes>(blob);
  REQUIRE(BlobView::open(bytes->span(), &view).ok());
  REQUIRE(prepare_model(view, &model).ok());
  return can::prepare_io_binding(view, model, &binding);
}

uint8_t* OpenedBinding::io_bytes() {
  return bytes->mutable_span().data + (view.io_section().data - bytes->data());
}

void OpenedBinding::reseal() {
  uint8_t* data = bytes->mutable_span().data;
  const uint32_t zero = 0;
  std::memcpy(data + blob::kCrcFieldOffset, &zero, 4);
  const uint32_t crc = crc32_update(0, data, bytes->size());
  std::memcpy(data + blob::kCrcFieldOffset, &crc, 4);
}

Status prepare_changed_binding(const std::function<void(uint8_t* io)>& change) {
  OpenedBinding opened;
  REQUIRE(opened.open(export_bound_mlp(binding_options())).ok());
  change(opened.io_bytes());
  opened.reseal();
  return opened.open(
      std::vector<uint8_t>(opened.bytes->data(), opened.bytes->data() + opened.bytes->size()));
}

}  // namespace flipnet::tools::testing

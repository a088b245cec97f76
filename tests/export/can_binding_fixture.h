// The binding tests' common start: tests/export/fixtures/binding.dbc bound to a 3-input,
// 2-output MLP through the real exporter, then opened and prepared by the runtime. The blob's
// binding, in the exporter's order: message 0 WheelSpeeds 0x120 (rx, E2E DataID 0x1234),
// 1 ExampleMessage 0x1F0 (rx, motohawk signals), 2 TorqueRequest 0x412 (tx), 3 SteerRequest
// 0x413 (tx, E2E DataID 0x0141); signals 0 WheelRaw obs[2], 1 Temperature obs[0],
// 2 AverageRadius obs[1], 3 Torque act[0], 4 Steer act[1].
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "runtime/blob_view.h"
#include "runtime/can/io_binding.h"
#include "runtime/model.h"
#include "tools/common/aligned_bytes.h"
#include "tools/export/export_options.h"

namespace flipnet::tools::testing {

std::string binding_dbc_path();
// --dbc binding.dbc --obs Temperature,AverageRadius,WheelRaw --act Torque,Steer
// --e2e WheelSpeeds:0x1234 --e2e SteerRequest:0x0141:2
ExportOptions binding_options();
// The MLP checkpoint (3 -> 8 -> 2) exported with `options`.
std::vector<uint8_t> export_bound_mlp(const ExportOptions& options);

// Offsets inside the kIo section of the bound blob.
constexpr size_t kIoMessageOffset = 32;
constexpr size_t io_message(uint32_t i) {
  return kIoMessageOffset + 40 * i;
}
constexpr size_t io_signal(uint32_t i) {
  return kIoMessageOffset + 4 * 40 + 56 * i;
}
// The name table, after the 5 SignalRecords: a NUL, then WheelSpeeds (offset 1), ExampleMessage
// (13), TorqueRequest (28), SteerRequest (42), WheelRaw (55), Temperature (64), AverageRadius
// (76), Torque (90), Steer (97), each NUL-terminated: 103 bytes.
constexpr size_t kIoNameTableOffset = io_signal(5);
constexpr uint32_t kIoNameTableBytes = 103;

struct OpenedBinding {
  std::unique_ptr<AlignedBytes> bytes;
  BlobView view;
  Model model;
  can::IoBinding binding;

  // Opens and prepares `blob`; the status of prepare_io_binding (open and prepare_model must
  // succeed, or the test fails).
  Status open(const std::vector<uint8_t>& blob);
  // The kIo section's first byte, for corruption tests.
  uint8_t* io_bytes();
  // Recomputes the blob's CRC after a change.
  void reseal();
};

// The status of prepare_io_binding on the default bound blob after `change` edited its kIo
// section in place and the CRC was re-sealed, so the check behind the CRC is what fires.
Status prepare_changed_binding(const std::function<void(uint8_t* io)>& change);

}  // namespace flipnet::tools::testing

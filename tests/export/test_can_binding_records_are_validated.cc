// prepare_io_binding refuses every inconsistent I/O record with its own Status and the record's
// index: each case corrupts one field of a good exported binding and re-seals the CRC, so the
// check behind the CRC is what fires. Blobs without the section still load; an unknown required
// section kind (what an older runtime sees in place of kIo) is refused.
#include <catch2/catch.hpp>

#include <cstring>
#include <functional>

#include "can_binding_fixture.h"
#include "runtime/crc32.h"
#include "tests/support/test_models.h"
#include "tools/export/exporter.h"

namespace flipnet::tools {
namespace {

using testing::io_message;
using testing::io_signal;

template <typename T>
void put(uint8_t* at, T value) {
  std::memcpy(at, &value, sizeof value);
}

Status corrupted(const std::function<void(uint8_t* io)>& change) {
  return testing::prepare_changed_binding(change);
}

void check_refused(const Status& s, ErrorCode code, uint32_t index) {
  CHECK(s.code == code);
  CHECK(s.has_index);
  CHECK(s.index == index);
}

TEST_CASE("binding records: the exported binding itself is accepted", "[binding]") {
  CHECK(corrupted([](uint8_t*) {}).ok());
}

TEST_CASE("binding records: identifiers out of range are refused", "[binding]") {
  check_refused(corrupted([](uint8_t* io) { put<uint32_t>(io + io_message(1), 0x800); }),
                ErrorCode::kBadCanId, 1);
  check_refused(corrupted([](uint8_t* io) {
                  put<uint32_t>(io + io_message(2), 0x20000000);
                  put<uint8_t>(io + io_message(2) + 4, 1);
                }),
                ErrorCode::kBadCanId, 2);
}

TEST_CASE("binding records: lengths invalid for classic or FD frames are refused", "[binding]") {
  check_refused(corrupted([](uint8_t* io) { put<uint8_t>(io + io_message(2) + 6, 9); }),
                ErrorCode::kBadPayloadLength, 2);
  check_refused(corrupted([](uint8_t* io) {
                  put<uint8_t>(io + io_message(2) + 5, 1);
                  put<uint8_t>(io + io_message(2) + 6, 10);
                }),
                ErrorCode::kBadPayloadLength, 2);
}

TEST_CASE("binding records: unknown direction, timeouts and duplicate ids are refused",
          "[binding]") {
  check_refused(corrupted([](uint8_t* io) { put<uint8_t>(io + io_message(0) + 7, 2); }),
                ErrorCode::kUnknownEnumValue, 0);
  check_refused(corrupted([](uint8_t* io) { put<uint32_t>(io + io_message(1) + 12, 0); }),
                ErrorCode::kIoBadTimeout, 1);
  check_refused(corrupted([](uint8_t* io) { put<uint32_t>(io + io_message(2) + 12, 5); }),
                ErrorCode::kIoBadTimeout, 2);
  check_refused(corrupted([](uint8_t* io) { put<uint32_t>(io + io_message(1), 0x120); }),
                ErrorCode::kIoDuplicateMessage, 1);
}

TEST_CASE("binding records: bad E2E settings are refused", "[binding]") {
  // max_delta_counter 0, data length other than the frame's, an unknown profile, a config on a
  // message without E2E.
  check_refused(corrupted([](uint8_t* io) { put<uint8_t>(io + io_message(0) + 26, 0); }),
                ErrorCode::kBadE2eConfig, 0);
  check_refused(corrupted([](uint8_t* io) { put<uint16_t>(io + io_message(0) + 22, 56); }),
                ErrorCode::kBadE2eConfig, 0);
  check_refused(corrupted([](uint8_t* io) { put<uint8_t>(io + io_message(0) + 16, 1); }),
                ErrorCode::kUnknownEnumValue, 0);
  check_refused(corrupted([](uint8_t* io) { put<uint16_t>(io + io_message(1) + 20, 7); }),
                ErrorCode::kBadE2eConfig, 1);
}

TEST_CASE("binding records: signals outside their message or on the E2E header are refused",
          "[binding]") {
  check_refused(corrupted([](uint8_t* io) { put<uint16_t>(io + io_signal(3) + 32, 60); }),
                ErrorCode::kSignalOutsidePayload, 3);
  check_refused(corrupted([](uint8_t* io) { put<double>(io + io_signal(1), 0.0); }),
                ErrorCode::kBadSignalScaling, 1);
  // WheelRaw moved from bytes 3-4 to bytes 2-3: byte 2 is the E2E counter.
  check_refused(corrupted([](uint8_t* io) { put<uint16_t>(io + io_signal(0) + 32, 16); }),
                ErrorCode::kSignalOverlapsE2eHeader, 0);
}

TEST_CASE("binding records: model and message indices must bind each input and output once",
          "[binding]") {
  check_refused(corrupted([](uint8_t* io) { put<uint32_t>(io + io_signal(1) + 44, 3); }),
                ErrorCode::kIoIndexOutOfRange, 1);
  check_refused(corrupted([](uint8_t* io) { put<uint32_t>(io + io_signal(2) + 44, 0); }),
                ErrorCode::kIoBindingIncomplete, 2);
  check_refused(corrupted([](uint8_t* io) { put<uint32_t>(io + io_signal(4) + 40, 9); }),
                ErrorCode::kIoIndexOutOfRange, 4);
  check_refused(corrupted([](uint8_t* io) { put<uint32_t>(io + io_signal(2) + 40, 2); }),
                ErrorCode::kIoIndexOutOfRange, 2);  // message 1's run no longer matches
  const Status counts = corrupted([](uint8_t* io) { put<uint32_t>(io + 8, 2); });
  CHECK(counts.code == ErrorCode::kIoBindingIncomplete);
  const Status size = corrupted([](uint8_t* io) { put<uint32_t>(io, 5); });
  CHECK(size.code == ErrorCode::kSizeMismatch);
}

TEST_CASE("binding records: a blob without the section loads and has no binding", "[binding]") {
  ExportOptions plain;
  plain.activation = blob::Activation::kRelu;
  testing::OpenedBinding opened;
  CHECK(opened.open(testing::export_bound_mlp(plain)).code == ErrorCode::kSectionMissing);
}

TEST_CASE(
    "binding records: an unknown required section kind is refused, as kIo by an older "
    "runtime",
    "[binding]") {
  const std::vector<uint8_t> blob = testing::export_bound_mlp(testing::binding_options());
  AlignedBytes bytes(blob);
  uint8_t* data = bytes.mutable_span().data;
  uint32_t table = 0, count = 0;
  std::memcpy(&count, data + 24, 4);
  std::memcpy(&table, data + 28, 4);
  bool changed = false;
  for (uint32_t i = 0; i < count; ++i) {
    uint32_t kind = 0;
    std::memcpy(&kind, data + table + 16 * i, 4);
    if (kind == static_cast<uint32_t>(blob::SectionKind::kIo)) {
      put<uint32_t>(data + table + 16 * i, 6);
      changed = true;
    }
  }
  REQUIRE(changed);
  put<uint32_t>(data + blob::kCrcFieldOffset, 0);
  put<uint32_t>(data + blob::kCrcFieldOffset, crc32_update(0, data, bytes.size()));
  BlobView view;
  CHECK(BlobView::open(bytes.span(), &view).code == ErrorCode::kUnknownSection);
}

}  // namespace
}  // namespace flipnet::tools

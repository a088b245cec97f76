// prepare_io_binding refuses every broken name of the kIo name table with its own ErrorCode and
// the record it belongs to ("I/O message name #2"): each case edits one offset or byte of a good
// exported binding (tests/export/can_binding_fixture.h lists the table) and re-seals the CRC.
#include <catch2/catch.hpp>

#include <cstring>

#include "can_binding_fixture.h"

namespace flipnet::tools {
namespace {

using testing::io_message;
using testing::io_signal;
using testing::kIoNameTableBytes;
using testing::kIoNameTableOffset;
using testing::prepare_changed_binding;

constexpr size_t kMessageNameOffset = 36;    // in a MessageRecord
constexpr size_t kSignalNameOffset = 48;     // in a SignalRecord
constexpr size_t kNameTableBytesField = 16;  // in the IoHeader

void put_u32(uint8_t* at, uint32_t value) {
  std::memcpy(at, &value, sizeof value);
}

void set_message_name(uint8_t* io, uint32_t message, uint32_t offset) {
  put_u32(io + io_message(message) + kMessageNameOffset, offset);
}

void set_signal_name(uint8_t* io, uint32_t signal, uint32_t offset) {
  put_u32(io + io_signal(signal) + kSignalNameOffset, offset);
}

// The table byte at `offset` (relative to the table) set to `c`.
void set_name_byte(uint8_t* io, uint32_t offset, uint8_t c) {
  io[kIoNameTableOffset + offset] = c;
}

void check_refused(const Status& s, ErrorCode code, const char* where, uint32_t index) {
  CHECK(s.code == code);
  CHECK(std::string(s.where) == where);
  CHECK(s.has_index);
  CHECK(s.index == index);
}

TEST_CASE("binding name checks: an offset outside the table is refused", "[binding]") {
  check_refused(
      prepare_changed_binding([](uint8_t* io) { set_message_name(io, 2, kIoNameTableBytes); }),
      ErrorCode::kIoNameOutOfBounds, "I/O message name", 2);
  check_refused(prepare_changed_binding([](uint8_t* io) { set_signal_name(io, 4, 0xFFFFFFFFu); }),
                ErrorCode::kIoNameOutOfBounds, "I/O signal name", 4);
}

TEST_CASE("binding name checks: a name without a NUL inside the table is refused", "[binding]") {
  // Steer's NUL is the table's last byte.
  check_refused(
      prepare_changed_binding([](uint8_t* io) { set_name_byte(io, kIoNameTableBytes - 1, 'X'); }),
      ErrorCode::kIoNameUnterminated, "I/O signal name", 4);
}

TEST_CASE("binding name checks: characters outside 0x21..0x7E are refused", "[binding]") {
  for (const uint8_t c : {uint8_t{0x20}, uint8_t{0x7F}, uint8_t{0x80}, uint8_t{0x09}}) {
    CAPTURE(c);
    // The 'r' of TorqueRequest (at 28).
    check_refused(prepare_changed_binding([c](uint8_t* io) { set_name_byte(io, 30, c); }),
                  ErrorCode::kIoNameNotPrintable, "I/O message name", 2);
  }
  // The last character of Temperature (at 64).
  check_refused(prepare_changed_binding([](uint8_t* io) { set_name_byte(io, 74, 0xFF); }),
                ErrorCode::kIoNameNotPrintable, "I/O signal name", 1);
  // The ends of the range are names (and differ from no other message's name).
  CHECK(prepare_changed_binding([](uint8_t* io) {
          set_name_byte(io, 28, '!');
          set_name_byte(io, 29, '~');
        }).ok());
}

TEST_CASE("binding name checks: an empty name is refused", "[binding]") {
  // Offset 12 is WheelSpeeds' NUL.
  check_refused(prepare_changed_binding([](uint8_t* io) { set_message_name(io, 1, 12); }),
                ErrorCode::kIoNameEmpty, "I/O message name", 1);
  check_refused(prepare_changed_binding([](uint8_t* io) { set_signal_name(io, 3, 12); }),
                ErrorCode::kIoNameEmpty, "I/O signal name", 3);
}

TEST_CASE("binding name checks: two messages with one name are refused, signals may share",
          "[binding]") {
  check_refused(prepare_changed_binding([](uint8_t* io) { set_message_name(io, 3, 1); }),
                ErrorCode::kIoDuplicateName, "I/O message name", 3);
  // Same spelling at another offset: ExampleMessage's name respelled "WheelSpeeds".
  check_refused(prepare_changed_binding([](uint8_t* io) {
                  std::memcpy(io + kIoNameTableOffset + 13, "WheelSpeeds\0\0\0", 15);
                }),
                ErrorCode::kIoDuplicateName, "I/O message name", 1);
  // Signals of different messages may carry one name (WheelSpeeds.Status, NoCycle.Status).
  CHECK(prepare_changed_binding([](uint8_t* io) { set_signal_name(io, 4, 90); }).ok());
}

TEST_CASE("binding name checks: names on some records but not others are refused", "[binding]") {
  check_refused(prepare_changed_binding([](uint8_t* io) { set_signal_name(io, 2, 0); }),
                ErrorCode::kIoNameMissing, "I/O signal name", 2);
  check_refused(prepare_changed_binding([](uint8_t* io) { set_message_name(io, 0, 0); }),
                ErrorCode::kIoNameMissing, "I/O message name", 0);
  // The table's first byte is the "no name" NUL.
  const Status first = prepare_changed_binding([](uint8_t* io) { set_name_byte(io, 0, 'A'); });
  CHECK(first.code == ErrorCode::kUnknownEnumValue);
  CHECK(std::string(first.where) == "I/O name table first byte");
}

TEST_CASE("binding name checks: a table size other than the section's rest is refused",
          "[binding]") {
  for (const uint32_t bytes : {kIoNameTableBytes - 1, kIoNameTableBytes + 1, 0u, 0xFFFFFFFFu}) {
    CAPTURE(bytes);
    const Status s = prepare_changed_binding(
        [bytes](uint8_t* io) { put_u32(io + kNameTableBytesField, bytes); });
    CHECK(s.code == ErrorCode::kSizeMismatch);
    CHECK(std::string(s.where) == "I/O section");
  }
}

TEST_CASE("binding name checks: the reserved words beside the names stay checked", "[binding]") {
  const Status header = prepare_changed_binding([](uint8_t* io) { put_u32(io + 20, 1); });
  CHECK(header.code == ErrorCode::kUnknownEnumValue);
  check_refused(prepare_changed_binding([](uint8_t* io) { put_u32(io + io_signal(1) + 52, 1); }),
                ErrorCode::kUnknownEnumValue, "I/O signal reserved", 1);
}

}  // namespace
}  // namespace flipnet::tools

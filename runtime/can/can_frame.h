// One CAN or CAN FD frame as the runtime hands it between a port and the signal codec. Plain data
// of a fixed 72-byte layout (the size of Linux's struct canfd_frame, though not its field order),
// so it can be copied by value, kept in rings and stored in a blob without a conversion step.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "runtime/span.h"
#include "runtime/status.h"

namespace flipnet::can {

constexpr uint32_t kMaxStandardId = 0x7FFu;       // 11-bit identifier
constexpr uint32_t kMaxExtendedId = 0x1FFFFFFFu;  // 29-bit identifier
constexpr uint32_t kMaxClassicPayload = 8;
constexpr uint32_t kMaxFdPayload = 64;

struct CanFrame {
  uint32_t id;       // offset 0: the identifier alone, no flag bits (unlike SocketCAN's can_id)
  uint8_t extended;  // offset 4: 1 = 29-bit identifier, 0 = 11-bit
  uint8_t fd;        // offset 5: 1 = CAN FD frame, 0 = classic CAN
  uint8_t length;    // offset 6: payload bytes, a valid length for the frame kind
  uint8_t reserved;  // offset 7: 0
  uint8_t data[kMaxFdPayload];  // offset 8: payload; bytes from `length` on are not part of it
};
static_assert(sizeof(CanFrame) == 72, "CanFrame layout");
static_assert(offsetof(CanFrame, data) == 8, "CanFrame layout");
static_assert(std::is_trivial<CanFrame>::value, "CanFrame must stay plain data");
static_assert(std::is_standard_layout<CanFrame>::value, "CanFrame must stay plain data");

// The CAN FD payload lengths above 8 bytes, for data length codes 9-15.
constexpr uint8_t kFdLengths[7] = {12, 16, 20, 24, 32, 48, 64};

// True for the payload lengths a CAN FD frame can carry: 0-8, 12, 16, 20, 24, 32, 48, 64. Other
// sizes (a DBC may declare 10 bytes) must be sent padded to the next valid one.
constexpr bool is_valid_fd_length(uint32_t length) {
  if (length <= kMaxClassicPayload) return true;
  for (uint8_t valid : kFdLengths) {
    if (length == valid) return true;
  }
  return false;
}

// The data length code of a valid payload length (0-15); 0xFF for an invalid length.
constexpr uint8_t dlc_from_length(uint32_t length) {
  if (length <= kMaxClassicPayload) return static_cast<uint8_t>(length);
  for (uint8_t i = 0; i < 7; ++i) {
    if (length == kFdLengths[i]) return static_cast<uint8_t>(9 + i);
  }
  return 0xFF;
}

// The payload length of a data length code. Classic CAN DLC 9-15 still means 8 bytes (ISO
// 11898-1); an FD DLC 9-15 means 12-64. dlc > 15 gives 0xFF.
constexpr uint8_t length_from_dlc(uint8_t dlc, bool fd) {
  if (dlc <= kMaxClassicPayload) return dlc;
  if (dlc > 15) return 0xFF;
  return fd ? kFdLengths[dlc - 9] : static_cast<uint8_t>(kMaxClassicPayload);
}

// Checks the identifier against its width, the flags are 0/1, reserved is 0 and the length is
// valid for the frame kind (classic at most 8 bytes).
Status validate_can_frame(const CanFrame& frame);

// The frame's payload as a span, never longer than data[] even for an invalid length field.
inline ByteSpan payload_of(const CanFrame& frame) {
  return {frame.data, frame.length < kMaxFdPayload ? frame.length : kMaxFdPayload};
}
inline MutableByteSpan payload_of(CanFrame& frame) {
  return {frame.data, frame.length < kMaxFdPayload ? frame.length : kMaxFdPayload};
}

}  // namespace flipnet::can

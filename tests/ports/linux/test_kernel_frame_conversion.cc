// CanFrame to and from the kernel's can_frame / canfd_frame: flag bits in can_id, 16 or 72 bytes,
// FDF and BRS on FD frames, and what a read that is not a data frame is classified as.
#include <linux/can.h>

#include <catch2/catch.hpp>
#include <cstring>

#include "ports/linux/can_kernel_frame.h"

using flipnet::can::CanFrame;
using flipnet::linux_port::from_kernel_frame;
using flipnet::linux_port::KernelFrameKind;
using flipnet::linux_port::to_kernel_frame;

namespace {

CanFrame frame_of(uint32_t id, bool extended, bool fd, uint8_t length) {
  CanFrame f{};
  f.id = id;
  f.extended = extended ? 1 : 0;
  f.fd = fd ? 1 : 0;
  f.length = length;
  for (uint8_t i = 0; i < length; ++i) f.data[i] = static_cast<uint8_t>(0xA0 + i);
  return f;
}

}  // namespace

TEST_CASE("classic and FD frames round-trip with the kernel's id flags and sizes") {
  const CanFrame cases[] = {frame_of(0x123, false, false, 4), frame_of(0x1ABCDE0F, true, false, 8),
                            frame_of(0x7FF, false, true, 64), frame_of(0x0, true, true, 12),
                            frame_of(0x55, false, false, 0)};
  for (const CanFrame& sent : cases) {
    canfd_frame raw;
    const size_t bytes = to_kernel_frame(sent, true, &raw);
    CHECK(bytes == (sent.fd ? CANFD_MTU : CAN_MTU));
    CHECK(((raw.can_id & CAN_EFF_FLAG) != 0) == (sent.extended == 1));
    CHECK((raw.can_id & (CAN_RTR_FLAG | CAN_ERR_FLAG)) == 0);
    CHECK(raw.len == sent.length);
    if (sent.fd) CHECK(raw.flags == (CANFD_FDF | CANFD_BRS));
    CanFrame back;
    std::memset(&back, 0xCC, sizeof back);
    uint8_t flags = 0xFF;
    REQUIRE(from_kernel_frame(raw, bytes, &back, &flags) == KernelFrameKind::kData);
    CHECK(std::memcmp(&back, &sent, sizeof back) == 0);  // unused data bytes come back zero
    CHECK(flags == (sent.fd ? CANFD_BRS : 0));
  }
}

TEST_CASE("an FD frame without bit-rate switch carries FDF alone") {
  canfd_frame raw;
  to_kernel_frame(frame_of(0x10, false, true, 16), false, &raw);
  CHECK(raw.flags == CANFD_FDF);
}

TEST_CASE("error, remote, truncated and badly sized reads are told apart") {
  canfd_frame raw{};
  CanFrame out{};
  uint8_t flags = 0;
  raw.can_id = CAN_ERR_FLAG | 0x40;
  raw.len = 8;
  CHECK(from_kernel_frame(raw, CAN_MTU, &out, &flags) == KernelFrameKind::kError);
  raw.can_id = CAN_RTR_FLAG | 0x123;
  CHECK(from_kernel_frame(raw, CAN_MTU, &out, &flags) == KernelFrameKind::kRemote);
  raw.can_id = 0x123;
  CHECK(from_kernel_frame(raw, 8, &out, &flags) == KernelFrameKind::kMalformed);
  raw.len = 9;  // classic frames carry at most 8
  CHECK(from_kernel_frame(raw, CAN_MTU, &out, &flags) == KernelFrameKind::kMalformed);
  raw.len = 10;  // not an FD length
  CHECK(from_kernel_frame(raw, CANFD_MTU, &out, &flags) == KernelFrameKind::kMalformed);
  raw.len = 12;
  raw.flags = CANFD_BRS | CANFD_ESI | CANFD_FDF;
  CHECK(from_kernel_frame(raw, CANFD_MTU, &out, &flags) == KernelFrameKind::kData);
  CHECK(flags == (CANFD_BRS | CANFD_ESI));
}

// Small pieces every HIL test uses: open a port or fail the test with its message, build frames,
// receive until a count arrives (poll between drains, as a loop would sleep), print bytes.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ports/linux/can_socket.h"
#include "runtime/can/can_frame.h"

namespace flipnet::linux_port::testing {

using linux_port::CanRxId;
using linux_port::CanSocket;
using linux_port::CanSocketConfig;
using linux_port::ReceivedCanFrame;

struct PortOptions {
  std::vector<CanRxId> rx_ids;
  bool needs_fd = false;
  bool bitrate_switch = true;
  int receive_buffer_bytes = 0;
  int send_buffer_bytes = 0;
  uint32_t error_classes = linux_port::kDefaultCanErrorClasses;
};

// Opens a CanSocket on `interface`; on failure the test fails with format_can_port_error's line.
std::unique_ptr<CanSocket> open_port(const char* interface, const PortOptions& options);

can::CanFrame make_frame(uint32_t id, bool extended, bool fd, const std::vector<uint8_t>& data);
std::vector<uint8_t> counting_bytes(size_t count, uint8_t first);

// Drains (bound 64 per call) until `count` frames arrived or timeout_ms passed.
std::vector<ReceivedCanFrame> receive_frames(CanSocket& port, size_t count, int timeout_ms);

// "cansend" text of a frame: 123#DEADBEEF, 1ABCDE0F#.., 123##1AABB.
std::string cansend_text(const can::CanFrame& frame, bool bitrate_switch);
std::string hex_bytes(const uint8_t* data, size_t size);

}  // namespace flipnet::linux_port::testing

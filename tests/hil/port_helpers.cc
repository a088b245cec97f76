#include "tests/hil/port_helpers.h"

#include <poll.h>
#include <time.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstring>

#include "ports/linux/can_port_error.h"

namespace flipnet::linux_port::testing {

std::unique_ptr<CanSocket> open_port(const char* interface, const PortOptions& options) {
  auto port = std::make_unique<CanSocket>();
  CanSocketConfig config;
  config.interface = interface;
  config.rx_ids = {options.rx_ids.data(), options.rx_ids.size()};
  config.needs_fd = options.needs_fd;
  config.fd_bitrate_switch = options.bitrate_switch;
  config.receive_buffer_bytes = options.receive_buffer_bytes;
  config.send_buffer_bytes = options.send_buffer_bytes;
  config.error_classes = options.error_classes;
  const linux_port::CanPortError error = port->open(config);
  char message[256];
  INFO(linux_port::format_can_port_error(error, message, sizeof message));
  REQUIRE(error.ok());
  return port;
}

can::CanFrame make_frame(uint32_t id, bool extended, bool fd, const std::vector<uint8_t>& data) {
  can::CanFrame frame{};
  frame.id = id;
  frame.extended = extended ? 1 : 0;
  frame.fd = fd ? 1 : 0;
  frame.length = static_cast<uint8_t>(data.size());
  std::memcpy(frame.data, data.data(), data.size() < 64 ? data.size() : 64);
  return frame;
}

std::vector<uint8_t> counting_bytes(size_t count, uint8_t first) {
  std::vector<uint8_t> bytes(count);
  for (size_t i = 0; i < count; ++i) bytes[i] = static_cast<uint8_t>(first + i);
  return bytes;
}

std::vector<ReceivedCanFrame> receive_frames(CanSocket& port, size_t count, int timeout_ms) {
  std::vector<ReceivedCanFrame> frames;
  ReceivedCanFrame batch[64];
  timespec start{}, now{};
  clock_gettime(CLOCK_MONOTONIC, &start);
  for (;;) {
    const auto result = port.receive({batch, 64});
    frames.insert(frames.end(), batch, batch + result.frames);
    if (frames.size() >= count) break;
    clock_gettime(CLOCK_MONOTONIC, &now);
    const long long elapsed =
        (now.tv_sec - start.tv_sec) * 1000LL + (now.tv_nsec - start.tv_nsec) / 1000000;
    if (elapsed >= timeout_ms) break;
    pollfd p{port.native_handle(), POLLIN, 0};
    poll(&p, 1, 20);
  }
  return frames;
}

std::string hex_bytes(const uint8_t* data, size_t size) {
  std::string text;
  char pair[3];
  for (size_t i = 0; i < size; ++i) {
    std::snprintf(pair, sizeof pair, "%02X", data[i]);
    text += pair;
  }
  return text;
}

std::string cansend_text(const can::CanFrame& frame, bool bitrate_switch) {
  char id[16];
  std::snprintf(id, sizeof id, frame.extended ? "%08X" : "%03X", frame.id);
  std::string text = id;
  text += frame.fd ? (bitrate_switch ? "##1" : "##0") : "#";
  return text + hex_bytes(frame.data, frame.length);
}

}  // namespace flipnet::linux_port::testing

// Send side, end to end: the bound blob's ActionFrames turn actions into the exact payloads the
// bit-layout reference vectors of docs/can-codec.md give (Torque 7|16@0+ = 0x1234 -> 12 34), clamp
// and report what does not fit, and protect SteerRequest with E2E P05, whose CRC is recomputed here
// bit by bit.
#include <catch2/catch.hpp>

#include <cmath>

#include "can_binding_fixture.h"
#include "runtime/can/action_frames.h"

namespace flipnet::tools {
namespace {

using can::CanFrame;

// CRC-16/CCITT-FALSE one bit at a time, independent of runtime/can/crc16.cc's table.
uint16_t crc16_bitwise(const std::vector<uint8_t>& bytes) {
  uint16_t crc = 0xFFFF;
  for (uint8_t b : bytes) {
    crc = static_cast<uint16_t>(crc ^ (b << 8));
    for (int i = 0; i < 8; ++i)
      crc = static_cast<uint16_t>((crc & 0x8000) ? (crc << 1) ^ 0x1021 : crc << 1);
  }
  return crc;
}

// Profile 05 with the header at byte 0: CRC over bytes 2..7, then DataID low, high.
std::vector<uint8_t> protected_payload(std::vector<uint8_t> payload, uint8_t counter,
                                       uint16_t data_id) {
  payload[2] = counter;
  std::vector<uint8_t> covered(payload.begin() + 2, payload.end());
  covered.push_back(static_cast<uint8_t>(data_id & 0xFF));
  covered.push_back(static_cast<uint8_t>(data_id >> 8));
  const uint16_t crc = crc16_bitwise(covered);
  payload[0] = static_cast<uint8_t>(crc & 0xFF);
  payload[1] = static_cast<uint8_t>(crc >> 8);
  return payload;
}

std::vector<uint8_t> payload(const CanFrame& f) {
  return {f.data, f.data + f.length};
}

struct Sender {
  testing::OpenedBinding opened;
  can::ActionFrames frames;
  CanFrame out[2] = {};
  can::EncodeReport report;
  uint8_t clamped[2] = {};
  Sender() {
    REQUIRE(opened.open(testing::export_bound_mlp(testing::binding_options())).ok());
    REQUIRE(frames.init(opened.binding).ok());
    REQUIRE(frames.frame_count() == 2);
  }
  void encode(float torque, float steer) {
    const float actions[2] = {torque, steer};
    REQUIRE(frames.encode_actions({actions, 2}, {out, 2}, &report, {clamped, 2}).ok());
  }
};

TEST_CASE("binding: actions become the golden payloads, E2E-protected where bound", "[binding]") {
  Sender s;
  s.encode(4660.0f, 12.3f);  // 0x1234; 12.3 / 0.1 = raw 123 = 0x007B
  CHECK(s.report.frame_count == 2);
  CHECK(s.report.clamped_count == 0);
  CHECK(s.out[0].id == 0x412);
  CHECK(s.out[0].extended == 0);
  CHECK(s.out[0].fd == 0);
  CHECK(payload(s.out[0]) == std::vector<uint8_t>{0x12, 0x34, 0, 0, 0, 0, 0, 0});
  CHECK(s.out[1].id == 0x413);
  CHECK(payload(s.out[1]) == protected_payload({0, 0, 0, 0x7B, 0x00, 0, 0, 0}, 0, 0x0141));
  s.encode(4660.0f, 12.3f);  // the counter advances per frame
  CHECK(payload(s.out[1]) == protected_payload({0, 0, 0, 0x7B, 0x00, 0, 0, 0}, 1, 0x0141));
}

TEST_CASE("binding: actions outside a signal's range are clamped and reported", "[binding]") {
  Sender s;
  s.encode(-5.0f, 150.0f);  // Torque [0|65535], Steer [-100|100] -> raw 1000 = 0x03E8
  CHECK(s.report.clamped_count == 2);
  CHECK(s.clamped[0] == 1);
  CHECK(s.clamped[1] == 1);
  CHECK(payload(s.out[0]) == std::vector<uint8_t>{0, 0, 0, 0, 0, 0, 0, 0});
  CHECK(payload(s.out[1]) == protected_payload({0, 0, 0, 0xE8, 0x03, 0, 0, 0}, 0, 0x0141));
  s.encode(1.0f, -1.0f);
  CHECK(s.report.clamped_count == 0);
  CHECK(s.clamped[1] == 0);
  CHECK(payload(s.out[1]) == protected_payload({0, 0, 0, 0xF6, 0xFF, 0, 0, 0}, 1, 0x0141));
}

TEST_CASE("binding: a NaN action is refused before any frame or counter changes", "[binding]") {
  Sender s;
  const float actions[2] = {1.0f, std::nanf("")};
  const Status status = s.frames.encode_actions({actions, 2}, {s.out, 2}, &s.report);
  CHECK(status.code == ErrorCode::kValueIsNaN);
  CHECK(status.index == 1);
  s.encode(0.0f, 0.0f);
  CHECK(s.out[1].data[2] == 0);  // still counter 0
  CanFrame one[1];
  const float two[2] = {0.0f, 0.0f};
  CHECK(s.frames.encode_actions({two, 2}, {one, 1}, &s.report).code == ErrorCode::kBadArgument);
  CHECK(s.frames.encode_actions({two, 1}, {s.out, 2}, &s.report).code == ErrorCode::kBadArgument);
}

}  // namespace
}  // namespace flipnet::tools

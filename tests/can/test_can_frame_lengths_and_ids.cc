#include <catch2/catch.hpp>

#include "runtime/can/can_frame.h"

using namespace flipnet::can;
using flipnet::ErrorCode;

TEST_CASE("valid CAN FD payload lengths and their data length codes", "[can_frame]") {
  const uint8_t lengths[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
  for (uint8_t dlc = 0; dlc < 16; ++dlc) {
    INFO("dlc " << int{dlc});
    CHECK(length_from_dlc(dlc, true) == lengths[dlc]);
    CHECK(length_from_dlc(dlc, false) == (dlc <= 8 ? dlc : 8));
    CHECK(dlc_from_length(lengths[dlc]) == dlc);
  }
  CHECK(length_from_dlc(16, true) == 0xFF);
  int valid = 0;
  for (uint32_t length = 0; length <= 100; ++length) {
    const bool expected = dlc_from_length(length) != 0xFF;
    CHECK(is_valid_fd_length(length) == expected);
    valid += expected ? 1 : 0;
  }
  CHECK(valid == 16);
  CHECK_FALSE(is_valid_fd_length(10));
  CHECK_FALSE(is_valid_fd_length(65));
}

TEST_CASE("a frame is checked for identifier width, kind and length", "[can_frame]") {
  CanFrame frame{};
  frame.id = 0x7FF;
  frame.length = 8;
  CHECK(validate_can_frame(frame).ok());
  frame.id = 0x800;
  CHECK(validate_can_frame(frame).code == ErrorCode::kBadCanId);
  frame.extended = 1;
  CHECK(validate_can_frame(frame).ok());
  frame.id = 0x20000000;  // 30 bits
  CHECK(validate_can_frame(frame).code == ErrorCode::kBadCanId);
  frame.id = 0x1FFFFFFF;
  frame.length = 12;  // FD length in a classic frame
  CHECK(validate_can_frame(frame).code == ErrorCode::kBadPayloadLength);
  frame.fd = 1;
  CHECK(validate_can_frame(frame).ok());
  frame.length = 13;
  CHECK(validate_can_frame(frame).code == ErrorCode::kBadPayloadLength);
  frame.length = 64;
  CHECK(validate_can_frame(frame).ok());
  frame.fd = 2;
  CHECK(validate_can_frame(frame).code == ErrorCode::kUnknownEnumValue);
  frame.fd = 1;
  frame.reserved = 1;
  CHECK(validate_can_frame(frame).code == ErrorCode::kUnknownEnumValue);
}

TEST_CASE("a frame's payload span never reaches past data[]", "[can_frame]") {
  CanFrame frame{};
  frame.length = 200;  // garbage from a bad source: the span stops at 64, validation refuses it
  CHECK(payload_of(frame).size == 64);
  frame.length = 5;
  CHECK(payload_of(frame).size == 5);
  CHECK(payload_of(frame).data == frame.data);
}

// Receive side, end to end: binding.dbc bound by the real exporter, the blob prepared by the
// runtime, and the reference frames of docs/can-codec.md (bit layout and E2E) fed to
// ObservationSlots: decoded slots, receive times, timeouts of 3 cycle times, and E2E verdicts.
#include <catch2/catch.hpp>

#include "can_binding_fixture.h"
#include "runtime/can/observation_slots.h"

namespace flipnet::tools {
namespace {

using can::CanFrame;
using can::E2eP05Status;
using can::FrameVerdict;
using testing::OpenedBinding;

constexpr int64_t kMs = 1000000;

CanFrame frame_of(uint32_t id, std::initializer_list<uint8_t> bytes) {
  CanFrame f{};
  f.id = id;
  f.length = static_cast<uint8_t>(bytes.size());
  uint8_t i = 0;
  for (uint8_t b : bytes) f.data[i++] = b;
  return f;
}

// The motohawk vector: Temperature 250.55, AverageRadius 3.2, Enable 1.
const CanFrame kMotohawk = frame_of(0x1F0, {0xC0, 0x06, 0xE0, 0, 0, 0, 0, 0});
// DataID 0x1234, bytes 3..7 = 11 22 33 44 55, counters 0, 1 and 255 (WheelRaw = 0x2211).
const CanFrame kWheels0 = frame_of(0x120, {0x21, 0x08, 0x00, 0x11, 0x22, 0x33, 0x44, 0x55});
const CanFrame kWheels1 = frame_of(0x120, {0xF2, 0x4F, 0x01, 0x11, 0x22, 0x33, 0x44, 0x55});
const CanFrame kWheels255 = frame_of(0x120, {0x6E, 0x9C, 0xFF, 0x11, 0x22, 0x33, 0x44, 0x55});

struct Receiver {
  OpenedBinding opened;
  can::ObservationSlots slots;
  Receiver() {
    REQUIRE(opened.open(testing::export_bound_mlp(testing::binding_options())).ok());
    REQUIRE(slots.init(opened.binding).ok());
  }
};

TEST_CASE("binding: the motohawk golden frame decodes into observation slots 0 and 1",
          "[binding]") {
  Receiver r;
  CHECK(r.slots.accept(kMotohawk, 5 * kMs) == FrameVerdict::kUpdated);
  CHECK(r.slots.values()[0] == Approx(250.55f));
  CHECK(r.slots.values()[1] == Approx(3.2f));
  CHECK(r.slots.received_ns(0) == 5 * kMs);
  CHECK_FALSE(r.slots.ever_received(2));
  CHECK(r.slots.accept(frame_of(0x1F0, {0x01, 0x00, 0x20, 0, 0, 0, 0, 0}), 6 * kMs) ==
        FrameVerdict::kUpdated);
  CHECK(r.slots.values()[0] == Approx(229.53f));
  CHECK(r.slots.values()[1] == 0.0f);
}

TEST_CASE("binding: slots are fresh for 3 DBC cycle times, then stale", "[binding]") {
  Receiver r;
  CHECK_FALSE(r.slots.is_fresh(0, 0));  // nothing received yet
  REQUIRE(r.slots.accept(kMotohawk, 0) == FrameVerdict::kUpdated);
  REQUIRE(r.slots.accept(kWheels0, 0) == FrameVerdict::kUpdated);
  CHECK(r.slots.is_fresh(0, 300 * kMs));  // ExampleMessage: 100 ms cycle
  CHECK_FALSE(r.slots.is_fresh(0, 300 * kMs + 1));
  CHECK(r.slots.is_fresh(2, 30 * kMs));  // WheelSpeeds: 10 ms cycle
  CHECK_FALSE(r.slots.is_fresh(2, 30 * kMs + 1));
  CHECK(r.slots.all_fresh(30 * kMs));
  CHECK_FALSE(r.slots.all_fresh(31 * kMs));
  CHECK(r.slots.message_is_fresh(1, 31 * kMs));
  CHECK_FALSE(r.slots.message_is_fresh(0, 31 * kMs));
  CHECK_FALSE(r.slots.message_is_fresh(2, 0));  // a send message is never fresh
}

TEST_CASE("binding: --rx-timeout-ms replaces the 3-cycle default", "[binding]") {
  ExportOptions o = testing::binding_options();
  o.can.rx_timeout = {"ExampleMessage:5"};
  OpenedBinding opened;
  REQUIRE(opened.open(testing::export_bound_mlp(o)).ok());
  can::ObservationSlots slots;
  REQUIRE(slots.init(opened.binding).ok());
  REQUIRE(slots.accept(kMotohawk, 0) == FrameVerdict::kUpdated);
  CHECK(slots.is_fresh(0, 5 * kMs));
  CHECK_FALSE(slots.is_fresh(0, 5 * kMs + 1));
}

TEST_CASE("binding: E2E-protected frames update slots only while the check says OK", "[binding]") {
  Receiver r;
  CHECK(r.slots.accept(kWheels0, 1) == FrameVerdict::kUpdated);
  CHECK(r.slots.e2e_status(0) == E2eP05Status::kOk);
  CHECK(r.slots.values()[2] == 8721.0f);  // 0x2211
  CHECK(r.slots.accept(kWheels1, 2) == FrameVerdict::kUpdated);
  CHECK(r.slots.received_ns(2) == 2);

  CHECK(r.slots.accept(kWheels1, 3) == FrameVerdict::kE2eRejected);  // repeated
  CHECK(r.slots.e2e_status(0) == E2eP05Status::kRepeated);
  CanFrame corrupt = kWheels1;
  corrupt.data[4] ^= 0x01;
  CHECK(r.slots.accept(corrupt, 4) == FrameVerdict::kE2eRejected);
  CHECK(r.slots.e2e_status(0) == E2eP05Status::kError);
  CHECK(r.slots.accept(kWheels255, 5) == FrameVerdict::kE2eRejected);  // 1 -> 255: max delta 1
  CHECK(r.slots.e2e_status(0) == E2eP05Status::kWrongSequence);
  CHECK(r.slots.e2e_rejections(0) == 3);
  CHECK(r.slots.received_ns(2) == 2);  // the rejected frames left the slot alone
  CHECK(r.slots.accept(kWheels0, 6) == FrameVerdict::kUpdated);  // 255 -> 0 resynchronised
  CHECK(r.slots.received_ns(2) == 6);
}

TEST_CASE("binding: frames of other ids, sent messages and wrong lengths leave slots alone",
          "[binding]") {
  Receiver r;
  CHECK(r.slots.accept(frame_of(0x7FF, {1, 2, 3}), 0) == FrameVerdict::kNotBound);
  CHECK(r.slots.accept(frame_of(0x412, {0x12, 0x34, 0, 0, 0, 0, 0, 0}), 0) ==
        FrameVerdict::kNotBound);
  CanFrame extended = kMotohawk;
  extended.extended = 1;
  CHECK(r.slots.accept(extended, 0) == FrameVerdict::kNotBound);
  CHECK(r.slots.accept(frame_of(0x1F0, {0xC0, 0x06, 0xE0}), 0) == FrameVerdict::kWrongFormat);
  CanFrame fd = kMotohawk;
  fd.fd = 1;
  CHECK(r.slots.accept(fd, 0) == FrameVerdict::kWrongFormat);
  CHECK_FALSE(r.slots.ever_received(0));
}

}  // namespace
}  // namespace flipnet::tools

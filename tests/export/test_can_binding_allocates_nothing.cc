// The ECU loop's CAN path is heap-free: accepting frames (with and without E2E) and encoding
// and protecting action frames make no allocation, counted by tests/support/allocation_counter.
#include <catch2/catch.hpp>

#include "can_binding_fixture.h"
#include "runtime/can/action_frames.h"
#include "runtime/can/observation_slots.h"
#include "tests/support/allocation_counter.h"

namespace flipnet::tools {
namespace {

TEST_CASE("binding: accept and encode_actions allocate nothing", "[binding]") {
  testing::OpenedBinding opened;
  REQUIRE(opened.open(testing::export_bound_mlp(testing::binding_options())).ok());
  can::ObservationSlots slots;
  can::ActionFrames sender;
  REQUIRE(slots.init(opened.binding).ok());
  REQUIRE(sender.init(opened.binding).ok());
  can::CanFrame motohawk{}, wheels{};
  motohawk.id = 0x1F0, motohawk.length = 8, motohawk.data[0] = 0xC0;
  wheels.id = 0x120, wheels.length = 8;
  const uint8_t golden[8] = {0x21, 0x08, 0x00, 0x11, 0x22, 0x33, 0x44, 0x55};
  for (int i = 0; i < 8; ++i) wheels.data[i] = golden[i];
  can::CanFrame out[2];
  can::EncodeReport report;
  const float actions[2] = {100.0f, -3.5f};

  flipnet::testing::AllocationCounter counter;
  int updated = 0;
  for (int64_t t = 0; t < 1000; ++t) {
    updated += slots.accept(motohawk, t) == can::FrameVerdict::kUpdated;
    updated += slots.accept(wheels, t) == can::FrameVerdict::kUpdated;  // then REPEATED
    updated += slots.all_fresh(t);
    if (!sender.encode_actions({actions, 2}, {out, 2}, &report).ok()) updated = -1000000;
  }
  CHECK(counter.stop() == 0);
  CHECK(updated == 1000 + 1 + 1000);
}

}  // namespace
}  // namespace flipnet::tools

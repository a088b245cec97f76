// The status frame's bytes against the FLIPNET_Status message of each shipped model's DBC, read
// by the project's DBC reader and decoded here bit by bit from the DBC's start|length: the
// layout in runtime/control/status_frame.h and the DBC the vehicle side uses cannot drift apart.
#include <catch2/catch.hpp>
#include <string>

#include "runtime/control/status_frame.h"
#include "tools/dbc/dbc_lookup.h"
#include "tools/dbc/dbc_reader.h"

namespace flipnet::control {
namespace {

uint64_t dbc_raw(const tools::DbcDatabase& db, const std::string& name,
                 const can::CanFrame& frame) {
  const tools::DbcSignalRef ref = tools::find_signal(db, "FLIPNET_Status." + name);
  REQUIRE(ref.signal->byte_order == tools::DbcByteOrder::kIntel);
  REQUIRE_FALSE(ref.signal->is_signed);
  uint64_t payload = 0;
  for (int i = 7; i >= 0; --i) payload = payload << 8 | frame.data[i];
  const uint64_t mask = ref.signal->length == 64 ? ~0ull : (1ull << ref.signal->length) - 1;
  return payload >> ref.signal->start_bit & mask;
}

}  // namespace

TEST_CASE("the status frame decodes through every model DBC's FLIPNET_Status", "[status]") {
  for (const char* task : {"lane-keeping", "double-integrator"}) {
    INFO(task);
    const tools::DbcDatabase db = tools::read_dbc_file(std::string(FLIPNET_SOURCE_DIR) +
                                                       "/models/" + task + "/" + task + ".dbc");
    const tools::DbcMessage& message = tools::find_message(db, "FLIPNET_Status");
    CHECK(message.id == 0x700);
    CHECK(message.length == kStatusFrameLength);
    StatusReport report;
    report.state = EcuState::kDegraded;
    report.bus_state = 2;
    report.alive = 0xA5;
    report.deadline_misses = 0x1234;
    report.stale_cycles = 0xBEEF;
    report.e2e_rejections = 77;
    report.drops = 5;
    const can::CanFrame frame = make_status_frame(report, 0x700, false);
    CHECK(frame.length == 8);
    CHECK(dbc_raw(db, "FLIPNET_State", frame) == 3);
    CHECK(dbc_raw(db, "FLIPNET_BusState", frame) == 2);
    CHECK(dbc_raw(db, "FLIPNET_Alive", frame) == 0xA5);
    CHECK(dbc_raw(db, "FLIPNET_DeadlineMisses", frame) == 0x1234);
    CHECK(dbc_raw(db, "FLIPNET_StaleCycles", frame) == 0xBEEF);
    CHECK(dbc_raw(db, "FLIPNET_E2eRejections", frame) == 77);
    CHECK(dbc_raw(db, "FLIPNET_Drops", frame) == 5);
  }
}

TEST_CASE("status counters saturate instead of wrapping", "[status]") {
  StatusReport report;
  report.deadline_misses = 70000;
  report.stale_cycles = 1u << 20;
  report.e2e_rejections = 256;
  report.drops = 1000;
  StatusReport back;
  REQUIRE(read_status_frame(make_status_frame(report, 0x18FF0001, true), &back));
  CHECK(back.deadline_misses == 0xFFFF);
  CHECK(back.stale_cycles == 0xFFFF);
  CHECK(back.e2e_rejections == 0xFF);
  CHECK(back.drops == 0xFF);
  CHECK(make_status_frame(report, 0x18FF0001, true).extended == 1);
}

}  // namespace flipnet::control

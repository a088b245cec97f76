// The exporter writes the DBC message and signal names into the kIo name table, and the runtime
// gives them back by record index and finds a message by name; slot_signal/action_signal lead
// from a model index to its SignalRecord. A blob whose section has no name table still prepares.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>

#include "can_binding_fixture.h"
#include "tools/common/tool_error.h"
#include "tools/export/io_plan.h"

namespace flipnet::tools {
namespace {

using testing::kIoNameTableBytes;
using testing::kIoNameTableOffset;

// "Message.Signal", as the ECU's diagnostics print a signal.
std::string qualified(const can::IoBinding& b, uint32_t signal) {
  return std::string(b.message_name(b.signals[signal].message_index)) + "." + b.signal_name(signal);
}

TEST_CASE("binding names: message and signal names round-trip from the DBC", "[binding]") {
  testing::OpenedBinding opened;
  REQUIRE(opened.open(testing::export_bound_mlp(testing::binding_options())).ok());
  const can::IoBinding& b = opened.binding;
  REQUIRE(b.has_names());
  CHECK(b.header->name_table_bytes == kIoNameTableBytes);
  CHECK(std::string(b.message_name(0)) == "WheelSpeeds");
  CHECK(std::string(b.message_name(1)) == "ExampleMessage");
  CHECK(std::string(b.message_name(2)) == "TorqueRequest");
  CHECK(std::string(b.message_name(3)) == "SteerRequest");
  CHECK(std::string(b.signal_name(0)) == "WheelRaw");
  CHECK(std::string(b.signal_name(1)) == "Temperature");
  CHECK(std::string(b.signal_name(2)) == "AverageRadius");
  CHECK(std::string(b.signal_name(3)) == "Torque");
  CHECK(std::string(b.signal_name(4)) == "Steer");  // given as --act Steer, stored as the DBC's
  CHECK(std::string(b.message_name(4)).empty());    // out of range: "", never a wild pointer
  CHECK(std::string(b.signal_name(5)).empty());

  // The table's exact bytes: a NUL, message names, then signal names, in record order.
  const char expected[] =
      "\0WheelSpeeds\0ExampleMessage\0TorqueRequest\0SteerRequest\0"
      "WheelRaw\0Temperature\0AverageRadius\0Torque\0Steer";
  static_assert(sizeof expected == kIoNameTableBytes, "fixture table size");
  CHECK(std::memcmp(opened.io_bytes() + kIoNameTableOffset, expected, sizeof expected) == 0);
  CHECK(opened.view.io_section().size == kIoNameTableOffset + kIoNameTableBytes);
}

TEST_CASE("binding names: find_message_by_name matches a whole name, case-sensitively",
          "[binding]") {
  testing::OpenedBinding opened;
  REQUIRE(opened.open(testing::export_bound_mlp(testing::binding_options())).ok());
  const can::IoBinding& b = opened.binding;
  CHECK(b.find_message_by_name("WheelSpeeds") == 0);
  CHECK(b.find_message_by_name("SteerRequest") == 3);
  CHECK(b.find_message_by_name("steerrequest") == can::kNoMessage);
  CHECK(b.find_message_by_name("SteerReq") == can::kNoMessage);
  CHECK(b.find_message_by_name("SteerRequestX") == can::kNoMessage);
  CHECK(b.find_message_by_name("NoCycle") == can::kNoMessage);  // in the DBC, not bound
  CHECK(b.find_message_by_name("Steer") == can::kNoMessage);    // a signal, not a message
  CHECK(b.find_message_by_name("") == can::kNoMessage);
  CHECK(b.find_message_by_name(nullptr) == can::kNoMessage);
}

TEST_CASE("binding names: slot_signal and action_signal lead to the bound SignalRecord",
          "[binding]") {
  testing::OpenedBinding opened;
  REQUIRE(opened.open(testing::export_bound_mlp(testing::binding_options())).ok());
  const can::IoBinding& b = opened.binding;
  CHECK(b.slot_signal(0) == 1);
  CHECK(b.slot_signal(1) == 2);
  CHECK(b.slot_signal(2) == 0);
  CHECK(b.slot_signal(3) == can::kNoSignal);
  CHECK(b.action_signal(0) == 3);
  CHECK(b.action_signal(1) == 4);
  CHECK(b.action_signal(2) == can::kNoSignal);
  CHECK(qualified(b, b.slot_signal(1)) == "ExampleMessage.AverageRadius");
  CHECK(qualified(b, b.action_signal(1)) == "SteerRequest.Steer");
}

TEST_CASE("binding names: a signal named in several messages keeps its plain DBC name",
          "[binding]") {
  ExportOptions o = testing::binding_options();
  o.can.obs = {"Temperature", "AverageRadius", "WheelSpeeds.Status"};
  testing::OpenedBinding opened;
  REQUIRE(opened.open(testing::export_bound_mlp(o)).ok());
  const uint32_t s = opened.binding.slot_signal(2);
  REQUIRE(s != can::kNoSignal);
  CHECK(std::string(opened.binding.signal_name(s)) == "Status");
  CHECK(qualified(opened.binding, s) == "WheelSpeeds.Status");
}

TEST_CASE("binding names: equal inputs give equal bytes, names included", "[binding]") {
  CHECK(testing::export_bound_mlp(testing::binding_options()) ==
        testing::export_bound_mlp(testing::binding_options()));
}

TEST_CASE("binding names: a section without a name table prepares and has no names", "[binding]") {
  IoPlan plan;
  testing::OpenedBinding named;
  REQUIRE(named.open(testing::export_bound_mlp(testing::binding_options())).ok());
  const can::IoBinding& n = named.binding;
  plan.header = *n.header;
  plan.messages.assign(n.messages, n.messages + n.message_count);
  plan.signals.assign(n.signals, n.signals + n.signal_count);
  const std::vector<uint8_t> bare = io_section_bytes(plan);  // no names in the plan
  REQUIRE(bare.size() == kIoNameTableOffset);

  // The named blob with its section cut back to the records: the freed bytes become padding.
  uint8_t* io = named.io_bytes();
  std::memset(io, 0, kIoNameTableOffset + kIoNameTableBytes);
  std::memcpy(io, bare.data(), bare.size());
  uint8_t* data = named.bytes->mutable_span().data;
  uint32_t count = 0, table = 0;
  std::memcpy(&count, data + 24, 4);
  std::memcpy(&table, data + 28, 4);
  bool cut = false;
  for (uint32_t i = 0; i < count; ++i) {
    blob::SectionRecord s{};
    std::memcpy(&s, data + table + 16 * i, sizeof s);
    if (s.kind != static_cast<uint32_t>(blob::SectionKind::kIo)) continue;
    s.bytes = static_cast<uint32_t>(bare.size());
    std::memcpy(data + table + 16 * i, &s, sizeof s);
    cut = true;
  }
  REQUIRE(cut);
  named.reseal();

  testing::OpenedBinding opened;
  REQUIRE(opened.open(std::vector<uint8_t>(data, data + named.bytes->size())).ok());
  const can::IoBinding& b = opened.binding;
  CHECK_FALSE(b.has_names());
  CHECK(b.header->name_table_bytes == 0);
  CHECK(std::string(b.message_name(0)).empty());
  CHECK(std::string(b.signal_name(0)).empty());
  CHECK(b.find_message_by_name("WheelSpeeds") == can::kNoMessage);
  CHECK(b.find_message_by_name("") == can::kNoMessage);
  CHECK(b.slot_signal(0) == 1);  // the record links need no names
  CHECK(b.find_message(0x120, false) == 0);

  // Without a table every offset must be 0: one left over is outside the (empty) table.
  blob::MessageRecord m{};
  std::memcpy(&m, opened.io_bytes() + testing::io_message(2), sizeof m);
  m.name_offset = 1;
  std::memcpy(opened.io_bytes() + testing::io_message(2), &m, sizeof m);
  opened.reseal();
  const Status s = opened.open(
      std::vector<uint8_t>(opened.bytes->data(), opened.bytes->data() + opened.bytes->size()));
  CHECK(s.code == ErrorCode::kIoNameOutOfBounds);
  CHECK(s.index == 2);
}

TEST_CASE("binding names: the exporter refuses a plan named only in part", "[binding]") {
  IoPlan plan;
  plan.messages.resize(1);
  plan.signals.resize(1);
  plan.message_names = {"M"};
  CHECK_THROWS_AS(io_section_bytes(plan), ToolError);
}

}  // namespace
}  // namespace flipnet::tools

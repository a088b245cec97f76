// The exporter's binding rules at the library level: the same inputs give the same bytes, a
// signal named ..._CRC moves the E2E header, and each refusal names what is wrong (the command-line
// tests in CMakeLists.txt check the same messages through flipnet-export).
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "can_binding_fixture.h"
#include "tools/common/tool_error.h"
#include "tools/export/inspect_binding.h"

namespace flipnet::tools {
namespace {

using Catch::Matchers::Contains;

void check_refused(const ExportOptions& o, const std::string& text) {
  CHECK_THROWS_WITH(testing::export_bound_mlp(o), Contains(text));
}

TEST_CASE("binding export: the same DBC and flags give the same bytes", "[binding]") {
  CHECK(testing::export_bound_mlp(testing::binding_options()) ==
        testing::export_bound_mlp(testing::binding_options()));
}

TEST_CASE("binding export: a 16-bit signal named ..._CRC puts the E2E header at its byte",
          "[binding]") {
  ExportOptions o = testing::binding_options();
  o.can.obs = {"Temperature", "AverageRadius", "Level"};  // CrcAt4: CRC at byte 4
  o.can.e2e = {"CrcAt4:5"};
  testing::OpenedBinding opened;
  REQUIRE(opened.open(testing::export_bound_mlp(o)).ok());
  const uint32_t m = opened.binding.find_message(0x510, false);
  REQUIRE(m != can::kNoMessage);
  CHECK(opened.binding.messages[m].e2e.offset_bits == 32);
  CHECK(opened.binding.messages[m].e2e.data_id == 5);
  CHECK(opened.binding.messages[m].e2e.max_delta_counter == 1);
  CHECK(opened.binding.messages[m].timeout_ms == 150);
}

TEST_CASE("binding export: refusals name the signal, message, file and line", "[binding]") {
  ExportOptions o = testing::binding_options();
  o.can.obs = {"Temperature", "AverageRadius"};
  check_refused(o, "--obs names 2 signals but the model has obs_dim 3");
  o = testing::binding_options();
  o.can.act = {"Torque", "NoSuchSignal"};
  check_refused(o, "--act item 2: " + testing::binding_dbc_path() + ": no signal 'NoSuchSignal'");
  o = testing::binding_options();
  o.can.obs = {"Temperature", "AverageRadius", "Status"};
  check_refused(o,
                "signal 'Status' is in 2 messages; name one of WheelSpeeds.Status, NoCycle.Status");
  o.can.obs = {"Temperature", "AverageRadius", "PageA"};
  check_refused(o, "binding.dbc:31: signal 'Muxed.PageA' is multiplexed");
  o.can.obs = {"Temperature", "AverageRadius", "WheelRaw"};
  o.can.act = {"Torque", "WheelSpeeds.Status"};
  check_refused(
      o, "message 'WheelSpeeds' (" + testing::binding_dbc_path() + ":14) would be both received");
  o = testing::binding_options();
  o.can.e2e = {"NoSuchMessage:1"};
  check_refused(o, "--e2e NoSuchMessage: " + testing::binding_dbc_path() + ": no message named");
  o.can.e2e = {"Muxed:1"};
  check_refused(o, "message 'Muxed'");
  o.can.e2e = {"ExampleMessage:1"};
  check_refused(o, "overlaps the E2E header (bytes 0-2)");
  o = testing::binding_options();
  o.can.obs = {"Temperature", "AverageRadius", "NoCycle.Pressure"};
  o.can.e2e = {};
  check_refused(
      o, "message 'NoCycle' (" + testing::binding_dbc_path() +
             ":18) is received (--obs item 3 'NoCycle.Pressure') but has no GenMsgCycleTime");
  o.can.rx_timeout = {"NoCycle:40"};
  CHECK_NOTHROW(testing::export_bound_mlp(o));
  o.can.rx_timeout = {"TorqueRequest:40"};
  check_refused(o, "is sent (--act), not received");
}

// ExampleMessage (100 ms cycle) and NoCycle (no GenMsgCycleTime) received, nothing protected.
ExportOptions cycle_and_no_cycle(std::vector<std::string> rx_timeout) {
  ExportOptions o = testing::binding_options();
  o.can.obs = {"Temperature", "AverageRadius", "NoCycle.Pressure"};
  o.can.e2e = {};
  o.can.rx_timeout = std::move(rx_timeout);
  return o;
}

// timeout_ms of ExampleMessage and NoCycle in the exported blob.
std::pair<uint32_t, uint32_t> exported_timeouts(const ExportOptions& o) {
  testing::OpenedBinding opened;
  REQUIRE(opened.open(testing::export_bound_mlp(o)).ok());
  const uint32_t example = opened.binding.find_message(0x1F0, false);
  const uint32_t no_cycle = opened.binding.find_message(0x1101, true);
  REQUIRE(example != can::kNoMessage);
  REQUIRE(no_cycle != can::kNoMessage);
  return {opened.binding.messages[example].timeout_ms,
          opened.binding.messages[no_cycle].timeout_ms};
}

TEST_CASE(
    "binding export: a default --rx-timeout-ms MS applies only to messages without a cycle time",
    "[binding]") {
  using Timeouts = std::pair<uint32_t, uint32_t>;
  CHECK(exported_timeouts(cycle_and_no_cycle({"40"})) == Timeouts{300, 40});
  CHECK(exported_timeouts(cycle_and_no_cycle({"NoCycle:70", "40"})) == Timeouts{300, 70});
  CHECK(exported_timeouts(cycle_and_no_cycle({"40", "ExampleMessage:5"})) == Timeouts{5, 40});
  CHECK(exported_timeouts(cycle_and_no_cycle({"ExampleMessage:5", "NoCycle:70", "40"})) ==
        Timeouts{5, 70});
  // A default where every received message has a cycle time changes no timeout.
  ExportOptions o = testing::binding_options();
  o.can.rx_timeout = {"999"};
  testing::OpenedBinding with_default, without;
  REQUIRE(with_default.open(testing::export_bound_mlp(o)).ok());
  REQUIRE(without.open(testing::export_bound_mlp(testing::binding_options())).ok());
  REQUIRE(with_default.binding.header->message_count == without.binding.header->message_count);
  for (uint32_t m = 0; m < without.binding.header->message_count; ++m)
    CHECK(with_default.binding.messages[m].timeout_ms == without.binding.messages[m].timeout_ms);
  CHECK(without.binding.messages[0].timeout_ms == 30);  // WheelSpeeds: 3 x 10 ms
}

TEST_CASE("binding export: --inspect shows the timeouts a default --rx-timeout-ms gave",
          "[binding]") {
  testing::OpenedBinding opened;
  REQUIRE(opened.open(testing::export_bound_mlp(cycle_and_no_cycle({"40"}))).ok());
  std::ostringstream out;
  describe_binding(out, opened.binding);
  CHECK_THAT(out.str(), Contains("ExampleMessage  id 0x1F0 standard CAN  rx  8 bytes  cycle 100 "
                                 "ms  timeout 300 ms"));
  CHECK_THAT(out.str(),
             Contains("NoCycle  id 0x1101 extended CAN  rx  8 bytes  cycle 0 ms  timeout 40 ms"));
}

TEST_CASE("binding export: --rx-timeout-ms refusals name the item", "[binding]") {
  check_refused(cycle_and_no_cycle({"40", "50"}),
                "--rx-timeout-ms 50: a second default timeout (the first is 40); give the "
                "default form MS once");
  check_refused(cycle_and_no_cycle({"NoCycle:40", "NoCycle:50"}),
                "--rx-timeout-ms NoCycle:50: a second timeout for message 'NoCycle'");
  check_refused(cycle_and_no_cycle({"NoCycle:40", "0x1101:50"}),
                "a second timeout for message 'NoCycle'");
  check_refused(cycle_and_no_cycle({"fast"}),
                "--rx-timeout-ms: 'fast' is neither MS (the default for every received message "
                "without a cycle time) nor MESSAGE:MS");
  check_refused(cycle_and_no_cycle({"0"}), "--rx-timeout-ms 0: must be at least 1 ms");
  check_refused(cycle_and_no_cycle({"NoCycle:0"}),
                "--rx-timeout-ms NoCycle: must be at least 1 ms");
  // Neither a cycle time nor any timeout: the message is named, and both forms are offered.
  check_refused(cycle_and_no_cycle({}),
                "has no GenMsgCycleTime; give its staleness limit with --rx-timeout-ms "
                "NoCycle:MS, or one for every such message with --rx-timeout-ms MS");
}

}  // namespace
}  // namespace flipnet::tools

// The exporter's binding rules at the library level: the same inputs give the same bytes, a
// signal named ..._CRC moves the E2E header, and each refusal names what is wrong (the command-line
// tests in CMakeLists.txt check the same messages through flipnet-export).
#include <catch2/catch.hpp>

#include <string>

#include "can_binding_fixture.h"
#include "tools/common/tool_error.h"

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

}  // namespace
}  // namespace flipnet::tools

// make_bus_binding refuses every binding the ECU's blob could not have been exported with, and
// says which flag item is wrong and where in the DBC, before the plant touches the bus.
#include <catch2/catch.hpp>
#include <string>

#include "tests/plant/model_binding.h"
#include "tools/common/tool_error.h"
#include "tools/dbc/dbc_reader.h"
#include "tools/plant/bus_binding.h"
#include "tools/sim/plant.h"

namespace flipnet::tools::plant::testing {
namespace {

using Catch::Matchers::Contains;

BindingFlags lane_keeping_flags() {
  return {{"LateralError", "HeadingError"},
          {"SteerRequest"},
          {"LK_Sensors:0x1100", "LK_SteerCmd:0x1200"},
          "FLIPNET_Status"};
}

std::string refusal(BindingFlags flags) {
  const auto m = model_binding("lane-keeping");
  try {
    make_bus_binding(m->db, flags, *m->plant);
  } catch (const ToolError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST_CASE("the shipped lane-keeping binding resolves to the DBC's layouts and E2E headers") {
  const auto m = model_binding("lane-keeping");
  const BusBinding& b = m->binding;
  REQUIRE(b.sensors.size() == 1);
  REQUIRE(b.actuators.size() == 1);
  CHECK(b.sensors[0].name == "LK_Sensors");
  CHECK(b.sensors[0].id == 0x100);
  REQUIRE(b.sensors[0].signals.size() == 2);
  CHECK(b.sensors[0].signals[0].name == "LateralError");
  CHECK(b.sensors[0].signals[0].layout.factor == 0.0005);
  CHECK(b.sensors[0].signals[1].index == 1);
  REQUIRE(b.sensors[0].e2e);
  CHECK(b.sensors[0].e2e->data_id == 0x1100);
  CHECK(b.sensors[0].e2e->offset_bits == 0);
  CHECK(b.sensors[0].e2e->data_length_bits == 64);
  CHECK(b.actuators[0].id == 0x200);
  REQUIRE(b.actuators[0].e2e);
  CHECK(b.actuators[0].e2e->data_id == 0x1200);
  CHECK(b.status.message.id == 0x700);
  CHECK(b.status.state.length == 4);
  CHECK(b.status.drops);
  CHECK(b.warnings.empty());
}

TEST_CASE("a signal count other than the plant's is refused naming the flag and the plant") {
  BindingFlags flags = lane_keeping_flags();
  flags.obs.push_back("SteerRequest");
  CHECK_THAT(refusal(flags), Contains("--obs names 3 signals but plant lane-keeping observes 2 "
                                      "(obs_lateral_offset_m, obs_heading_error_deg)"));
  flags = lane_keeping_flags();
  flags.act.clear();
  CHECK_THAT(refusal(flags), Contains("--act names 0 signals but plant lane-keeping takes 1"));
}

TEST_CASE("a signal the DBC does not have is refused naming the flag item and the file") {
  BindingFlags flags = lane_keeping_flags();
  flags.obs[1] = "HeadingErr";
  const std::string error = refusal(flags);
  CHECK_THAT(error, Contains("--obs item 2: "));
  CHECK_THAT(error, Contains("lane-keeping.dbc"));
  CHECK_THAT(error, Contains("HeadingErr"));
}

TEST_CASE("a message both sent and received is refused") {
  BindingFlags flags = lane_keeping_flags();
  flags.act = {"LK_Sensors.LK_Sensors_Counter"};
  CHECK_THAT(refusal(flags), Contains("would be both sent and received"));
}

TEST_CASE("an E2E flag on an unbound message, given twice, or malformed is refused by name") {
  BindingFlags flags = lane_keeping_flags();
  flags.e2e.push_back("FLIPNET_Status:0x1700");
  CHECK_THAT(refusal(flags), Contains("--e2e FLIPNET_Status:0x1700: message 'FLIPNET_Status'"));
  CHECK_THAT(refusal(flags), Contains("carries no --obs or --act signal"));
  flags = lane_keeping_flags();
  flags.e2e.push_back("LK_Sensors:0x1101");
  CHECK_THAT(refusal(flags), Contains("is given twice"));
  flags = lane_keeping_flags();
  flags.e2e = {"LK_Sensors"};
  CHECK_THAT(refusal(flags), Contains("--e2e: 'LK_Sensors' is not MESSAGE:DATA_ID"));
}

TEST_CASE("the status message must be unbound and carry FLIPNET_State") {
  BindingFlags flags = lane_keeping_flags();
  flags.status = "LK_Sensors";
  CHECK_THAT(refusal(flags), Contains("--status LK_Sensors: message 'LK_Sensors'"));
  CHECK_THAT(refusal(flags), Contains("already carries --obs or --act signals"));
  flags.status = "NoSuchStatus";
  CHECK_THAT(refusal(flags), Contains("--status NoSuchStatus: "));
  flags.status = "";
  CHECK_THAT(refusal(flags), Contains("--status is required"));

  const DbcDatabase db = parse_dbc(
      "VERSION \"\"\nBU_: A B\nBO_ 256 S: 8 A\n SG_ X : 0|16@1- (1,0) [0|0] \"\" B\n"
      " SG_ Y : 16|16@1- (1,0) [0|0] \"\" B\nBO_ 512 C: 8 B\n SG_ U : 0|16@1- (1,0) [0|0] \"\" A\n"
      "BO_ 1792 Status: 8 B\n SG_ Mode : 0|4@1+ (1,0) [0|3] \"\" A\n",
      "plain.dbc");
  const auto plant = sim::make_plant("double-integrator");
  try {
    make_bus_binding(db, {{"X", "Y"}, {"U"}, {}, "Status"}, *plant);
    FAIL("accepted a status message without FLIPNET_State");
  } catch (const ToolError& e) {
    CHECK_THAT(e.what(), Contains("--status Status: message 'Status' (plain.dbc:8) has no signal "
                                  "FLIPNET_State"));
  }
}

TEST_CASE("a bound message with a CRC signal but no --e2e gives a warning") {
  const auto m = model_binding("lane-keeping");
  BindingFlags flags = lane_keeping_flags();
  flags.e2e = {"LK_SteerCmd:0x1200"};
  const BusBinding b = make_bus_binding(m->db, flags, *m->plant);
  REQUIRE(b.warnings.size() == 1);
  CHECK_THAT(b.warnings[0], Contains("'LK_Sensors'") && Contains("no --e2e"));
}

}  // namespace
}  // namespace flipnet::tools::plant::testing

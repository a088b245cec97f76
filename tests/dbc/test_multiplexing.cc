// Multiplexed signals are read and marked (docs/dbc.md): M is the switch, mN is present
// while the switch is N, mNM is both, and SG_MUL_VAL_ names the switch and its value ranges.
// Decoding by switch value is the binding step's job.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "tests/dbc/dbc_test_support.h"
#include "tools/dbc/dbc_reader.h"

namespace flipnet::tools::testing {

TEST_CASE("mux: M, mN, mNM and SG_MUL_VAL_ ranges") {
  const DbcDatabase db = parse(
      "BO_ 1 Mux: 8 ECU\n"
      " SG_ Page M : 0|8@1+ (1,0) [0|0] \"\" ECU\n"
      " SG_ Plain : 56|8@1+ (1,0) [0|0] \"\" ECU\n"
      " SG_ Speed m0 : 8|16@1+ (0.01,0) [0|0] \"km/h\" ECU\n"
      " SG_ SubPage m1M : 8|8@1+ (1,0) [0|0] \"\" ECU\n"
      " SG_ Deep m3 : 16|8@1+ (1,0) [0|0] \"\" ECU\n"
      " SG_ Big m4294967296 : 24|8@1+ (1,0) [0|0] \"\" ECU\n"
      "SG_MUL_VAL_ 1 SubPage Page 1-1;\n"
      "SG_MUL_VAL_ 1 Deep SubPage 3-5, 7-7,9-12 ;\n");
  CHECK(signal_of(db, "Mux.Page").mux_role == DbcMuxRole::kSwitch);
  CHECK(signal_of(db, "Mux.Plain").mux_role == DbcMuxRole::kNone);
  const DbcSignal& speed = signal_of(db, "Mux.Speed");
  CHECK(speed.mux_role == DbcMuxRole::kMultiplexed);
  CHECK(speed.mux_value == 0);
  CHECK(speed.mux_switch.empty());
  const DbcSignal& sub_page = signal_of(db, "Mux.SubPage");
  CHECK(sub_page.mux_role == DbcMuxRole::kMultiplexedSwitch);
  CHECK(sub_page.mux_value == 1);
  CHECK(sub_page.mux_switch == "Page");
  const DbcSignal& deep = signal_of(db, "Mux.Deep");
  CHECK(deep.mux_value == 3);
  CHECK(deep.mux_switch == "SubPage");
  REQUIRE(deep.mux_ranges.size() == 3);
  CHECK(deep.mux_ranges[0].low == 3);
  CHECK(deep.mux_ranges[0].high == 5);
  CHECK(deep.mux_ranges[1].low == 7);
  CHECK(deep.mux_ranges[2].high == 12);
  CHECK(signal_of(db, "Mux.Big").mux_value == 4294967296u);
  CHECK(db.warnings.empty());
}

TEST_CASE("mux: bad indicators are errors") {
  for (const char* indicator : {"m", "mx", "M1", "m1MM", "m-1", "m99999999999999999999"}) {
    INFO(indicator);
    CHECK(parse_error("BO_ 1 Mux: 8 ECU\n SG_ S " + std::string(indicator) +
                      " : 0|8@1+ (1,0) [0|0] \"\" ECU\n") ==
          "test.dbc:2: expected ':' or the multiplexer indicator M, mN or mNM (near '" +
              std::string(indicator) + "')");
  }
}

TEST_CASE("mux: the production files' multiplexed messages") {
  const auto count = [](const DbcDatabase& db, DbcMuxRole role) {
    size_t n = 0;
    for (const DbcMessage& message : db.messages)
      for (const DbcSignal& signal : message.signals) n += signal.mux_role == role ? 1 : 0;
    return n;
  };
  const DbcDatabase db = read_dbc_file(production_dbc("tesla_can.dbc"));
  CHECK(count(db, DbcMuxRole::kSwitch) == 2);
  CHECK(count(db, DbcMuxRole::kMultiplexed) == 36);
  const DbcDatabase vw = read_dbc_file(production_dbc("vw_mqb.dbc"));
  CHECK(count(vw, DbcMuxRole::kSwitch) == 1);
  CHECK(count(vw, DbcMuxRole::kMultiplexed) == 21);
  CHECK(signal_of(db, "UI_autopilotControl.UI_autopilotControlIndex").mux_role ==
        DbcMuxRole::kSwitch);
  CHECK(signal_of(db, "UI_autopilotControl.UI_hovEnabled").mux_value == 0);
}

}  // namespace flipnet::tools::testing

// find_signal and find_message: what a binding or a user names, found or refused with a message
// that lists what would have matched.
#include <catch2/catch.hpp>

#include <string>

#include "tests/dbc/dbc_test_support.h"
#include "tools/dbc/dbc_lookup.h"
#include "tools/dbc/dbc_reader.h"

namespace flipnet::tools::testing {
namespace {

const std::string kText =
    "BO_ 100 WheelFront: 8 ECU\n"
    " SG_ Speed : 0|16@1+ (0.01,0) [0|655.35] \"km/h\" ECU\n"
    " SG_ FrontOnly : 16|8@1+ (1,0) [0|0] \"\" ECU\n"
    "BO_ 101 WheelRear: 8 ECU\n"
    " SG_ Speed : 0|16@1+ (0.01,0) [0|655.35] \"km/h\" ECU\n"
    "BO_ 2147483748 WheelExt: 8 ECU\n"  // extended 100
    " SG_ Speed : 0|16@1+ (0.01,0) [0|655.35] \"km/h\" ECU\n"
    " SG_ Broken : 60|8@1+ (1,0) [0|0] \"\" ECU\n";

}  // namespace

TEST_CASE("find_signal: a unique name, or MESSAGE.SIGNAL") {
  const DbcDatabase db = parse(kText);
  const DbcSignalRef front_only = find_signal(db, "FrontOnly");
  CHECK(front_only.message->name == "WheelFront");
  CHECK(front_only.signal->name == "FrontOnly");
  const DbcSignalRef rear = find_signal(db, "WheelRear.Speed");
  CHECK(rear.message->id == 101);
  CHECK(rear.signal == &db.messages[1].signals[0]);
}

TEST_CASE("find_signal: an ambiguous name lists every MESSAGE.SIGNAL") {
  const DbcDatabase db = parse(kText);
  CHECK_THROWS_WITH(find_signal(db, "Speed"),
                    "test.dbc: signal 'Speed' is in 3 messages; name one of WheelFront.Speed, "
                    "WheelRear.Speed, WheelExt.Speed");
  const DbcDatabase tesla = read_dbc_file(production_dbc("tesla_can.dbc"));
  CHECK_THROWS_WITH(find_signal(tesla, "EPAS_torsionBarTorque"),
                    Catch::Contains("signal 'EPAS_torsionBarTorque' is in 2 messages; name one "
                                    "of EPAS_sysStatus.EPAS_torsionBarTorque, "
                                    "EPAS3P_sysStatus.EPAS_torsionBarTorque"));
  // The two differ: only MESSAGE.SIGNAL says which range the binding gets.
  CHECK(find_signal(tesla, "EPAS_sysStatus.EPAS_torsionBarTorque").signal->maximum == 0.0);
  CHECK(find_signal(tesla, "EPAS3P_sysStatus.EPAS_torsionBarTorque").signal->maximum == 20.45);
}

TEST_CASE("find_signal: what is not there is named, with near misses in letter case") {
  const DbcDatabase db = parse(kText);
  CHECK_THROWS_WITH(find_signal(db, "Nothing"), "test.dbc: no signal 'Nothing' in any message");
  CHECK_THROWS_WITH(find_signal(db, "frontonly"),
                    "test.dbc: no signal 'frontonly' in any message (did you mean "
                    "WheelFront.FrontOnly?)");
  CHECK_THROWS_WITH(find_signal(db, "Wheel.Speed"), "test.dbc: no message 'Wheel'");
  CHECK_THROWS_WITH(find_signal(db, "wheelrear.Speed"),
                    "test.dbc: no message 'wheelrear' (did you mean WheelRear?)");
  CHECK_THROWS_WITH(find_signal(db, "WheelRear.FrontOnly"),
                    "test.dbc: message 'WheelRear' has no signal 'FrontOnly'");
  CHECK_THROWS_WITH(find_signal(db, "WheelRear.speed"),
                    "test.dbc: message 'WheelRear' has no signal 'speed' (did you mean "
                    "WheelRear.Speed?)");
  CHECK_THROWS_WITH(find_signal(db, "WheelExt.Broken"),
                    "test.dbc:8: signal 'Broken' (Intel, LSB at bit 60, 8 bits) does not fit "
                    "message 'WheelExt' of 8 bytes: it needs 9 bytes");
}

TEST_CASE("find_message: by name, decimal or hex id, and one id for two frames is ambiguous") {
  const DbcDatabase db = parse(kText);
  CHECK(find_message(db, "WheelRear").id == 101);
  CHECK(find_message(db, "101").name == "WheelRear");
  CHECK(find_message(db, "0x65").name == "WheelRear");
  CHECK_THROWS_WITH(find_message(db, "0x64"),
                    "test.dbc: id 0x64 is used by WheelFront, WheelExt (standard and extended); "
                    "name the message");
  CHECK_THROWS_WITH(find_message(db, "0x"), "test.dbc: no message named or with id '0x'");
  CHECK_THROWS_WITH(find_message(db, "-101"), "test.dbc: no message named or with id '-101'");
  CHECK_THROWS_WITH(find_message(db, "999"), "test.dbc: no message named or with id '999'");
}

}  // namespace flipnet::tools::testing

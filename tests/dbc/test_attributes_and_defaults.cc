// GenMsgCycleTime, VFrameFormat and GenSigStartValue: the BA_ value where there is one, the
// BA_DEF_DEF_ default everywhere else, whatever order the statements come in. The production
// fixtures define none of them (only ESR.dbc's BusType), so these texts are the test; canmatrix
// would not do as reference here: it reads GenMsgCycleTime from BA_ only, ignoring defaults.
#include <catch2/catch.hpp>

#include <string>

#include "tests/dbc/dbc_test_support.h"

namespace flipnet::tools::testing {
namespace {

const std::string kMessages =
    "BU_: ECU Gateway\n"
    "BO_ 100 Fast: 8 ECU\n"
    " SG_ Torque : 0|16@1- (0.1,0) [-3276.8|3276.7] \"Nm\" Gateway\n"
    " SG_ Mode : 16|4@1+ (1,0) [0|15] \"\" Gateway\n"
    "BO_ 200 Slow: 8 ECU\n"
    " SG_ Level : 0|8@1+ (0.5,0) [0|127.5] \"%\" Gateway\n"
    "BO_ 2147484648 Ext: 8 ECU\n";  // 0x80000000 | 1000

// CANdb++'s definition: the index of StandardCAN_FD is 14, of ExtendedCAN_FD 15.
const std::string kFrameFormatEnum =
    "BA_DEF_ BO_ \"VFrameFormat\" ENUM \"StandardCAN\",\"ExtendedCAN\",\"reserved\",\"J1939PG\","
    "\"reserved\",\"reserved\",\"reserved\",\"reserved\",\"reserved\",\"reserved\",\"reserved\","
    "\"reserved\",\"reserved\",\"reserved\",\"StandardCAN_FD\",\"ExtendedCAN_FD\";\n";

}  // namespace

TEST_CASE("attributes: without them, no cycle, classic CAN and no start value") {
  const DbcDatabase db = parse(kMessages);
  for (const DbcMessage& message : db.messages) {
    CHECK(message.cycle_time_ms == 0);
    CHECK(!message.fd);
    for (const DbcSignal& signal : message.signals) CHECK(!signal.start_value_raw);
  }
}

TEST_CASE("attributes: BA_DEF_DEF_ defaults apply where BA_ says nothing") {
  const DbcDatabase db = parse(
      "BA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 65535;\n"
      "BA_DEF_ SG_ \"GenSigStartValue\" FLOAT -3.4E+038 3.4E+038;\n" +
      kFrameFormatEnum +
      "BA_DEF_DEF_ \"GenMsgCycleTime\" 100;\n"
      "BA_DEF_DEF_ \"GenSigStartValue\" 0;\n"
      "BA_DEF_DEF_ \"VFrameFormat\" \"StandardCAN\";\n" +
      kMessages +
      "BA_ \"GenMsgCycleTime\" BO_ 100 10;\n"
      "BA_ \"VFrameFormat\" BO_ 200 14;\n"
      "BA_ \"VFrameFormat\" BO_ 2147484648 1;\n"
      "BA_ \"GenSigStartValue\" SG_ 100 Torque -250;\n"
      "BA_ \"GenSigStartValue\" SG_ 200 Level 1.5E+002;\n");
  REQUIRE(db.messages.size() == 3);
  const DbcMessage& fast = db.messages[0];
  const DbcMessage& slow = db.messages[1];
  const DbcMessage& ext = db.messages[2];
  CHECK(fast.cycle_time_ms == 10);
  CHECK(slow.cycle_time_ms == 100);
  CHECK(ext.cycle_time_ms == 100);
  CHECK(!fast.fd);
  CHECK(slow.fd);
  CHECK(!ext.fd);  // ExtendedCAN
  CHECK(ext.extended);
  CHECK(signal_of(db, "Fast.Torque").start_value_raw == -250.0);
  CHECK(signal_of(db, "Fast.Mode").start_value_raw == 0.0);  // the default
  CHECK(signal_of(db, "Slow.Level").start_value_raw == 150.0);
  CHECK(db.warnings.empty());
}

TEST_CASE("attributes: the order of BA_DEF_, BA_ and BA_DEF_DEF_ does not matter") {
  const DbcDatabase db = parse(kMessages +
                               "BA_ \"GenMsgCycleTime\" BO_ 200 1000;\n"
                               "BA_DEF_DEF_ \"GenMsgCycleTime\" 50;\n"
                               "BA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 65535;\n");
  CHECK(db.messages[0].cycle_time_ms == 50);
  CHECK(db.messages[1].cycle_time_ms == 1000);
  CHECK(db.warnings.empty());
}

TEST_CASE("attributes: VFrameFormat as ENUM index, ENUM name, INT and STRING") {
  SECTION("ENUM: a BA_ index and a name as default") {
    const DbcDatabase db =
        parse(kFrameFormatEnum + "BA_DEF_DEF_ \"VFrameFormat\" \"StandardCAN_FD\";\n" + kMessages +
              "BA_ \"VFrameFormat\" BO_ 100 0;\n"
              "BA_ \"VFrameFormat\" BO_ 2147484648 15;\n");
    CHECK(!db.messages[0].fd);
    CHECK(db.messages[1].fd);
    CHECK(db.messages[2].fd);
  }
  SECTION("INT: 14 and 15 are CAN FD") {
    const DbcDatabase db = parse("BA_DEF_ BO_ \"VFrameFormat\" INT 0 15;\n" + kMessages +
                                 "BA_ \"VFrameFormat\" BO_ 100 14;\n"
                                 "BA_ \"VFrameFormat\" BO_ 200 15;\n"
                                 "BA_ \"VFrameFormat\" BO_ 2147484648 1;\n");
    CHECK(db.messages[0].fd);
    CHECK(db.messages[1].fd);
    CHECK(!db.messages[2].fd);
  }
  SECTION("STRING") {
    const DbcDatabase db = parse("BA_DEF_ BO_ \"VFrameFormat\" STRING;\n" + kMessages +
                                 "BA_ \"VFrameFormat\" BO_ 100 \"ExtendedCAN_FD\";\n");
    CHECK(db.messages[0].fd);
    CHECK(!db.messages[1].fd);
  }
  SECTION("an index past the ENUM is an error at its line") {
    CHECK(parse_error(kFrameFormatEnum + kMessages + "BA_ \"VFrameFormat\" BO_ 100 16;\n") ==
          "test.dbc:9: VFrameFormat is not an index of its ENUM of 16 names (line 1) (near '16')");
  }
}

TEST_CASE("attributes: values the reader cannot use are errors at their line") {
  const std::string cycle = "BA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 65535;\n";  // line 1
  CHECK(parse_error(cycle + kMessages + "BA_ \"GenMsgCycleTime\" BO_ 100 \"fast\";\n") ==
        "test.dbc:9: attribute 'GenMsgCycleTime' needs a number (near '\"fast\"')");
  CHECK(parse_error(cycle + kMessages + "BA_ \"GenMsgCycleTime\" BO_ 100 2.5;\n") ==
        "test.dbc:9: GenMsgCycleTime must be a whole number of milliseconds, 0 or more (near "
        "'2.5')");
  CHECK(parse_error(cycle + "BA_DEF_DEF_ \"GenMsgCycleTime\" -1;\n" + kMessages) ==
        "test.dbc:2: GenMsgCycleTime must be a whole number of milliseconds, 0 or more (near "
        "'-1')");
  CHECK(parse_error("BA_DEF_ SG_ \"GenMsgCycleTime\" INT 0 65535;\n" + kMessages) ==
        "test.dbc:1: attribute 'GenMsgCycleTime' is defined for signals (SG_); it applies to "
        "messages (BO_)");
  CHECK(parse_error("BA_DEF_ SG_ \"GenSigStartValue\" STRING;\n" + kMessages) ==
        "test.dbc:1: attribute 'GenSigStartValue' must be INT, HEX or FLOAT");
  CHECK(parse_error(kMessages + "BA_ \"GenMsgCycleTime\" SG_ 100 Torque 10;\n") ==
        "test.dbc:8: attribute 'GenMsgCycleTime' applies to messages (BO_), not to signals "
        "(SG_) (near '10')");
}

TEST_CASE("attributes: others are parsed and dropped, loose ends are warnings") {
  const DbcDatabase db = parse(
      "BA_DEF_ \"BusType\" STRING;\n"
      "BA_DEF_ BU_ \"NodeLayerModules\" STRING;\n"
      "BA_DEF_ BO_ \"GenMsgSendType\" ENUM \"Cyclic\",\"NotUsed\",\"IfActive\";\n"
      "BA_DEF_ BO_ \"CANFD_BRS\" ENUM \"0\",\"1\";\n"
      "BA_DEF_ EV_ \"Env\" HEX 0 255;\n"
      "BA_DEF_DEF_ \"BusType\" \"CAN FD\";\n"
      "BA_DEF_DEF_ \"GenMsgSendType\" \"Cyclic\";\n" +
      kMessages +                      // lines 8-14
      "BA_ \"BusType\" \"CAN FD\";\n"  // 15
      "BA_ \"NodeLayerModules\" BU_ ECU \"CANoeILNVector.dll\";\n"
      "BA_ \"GenMsgSendType\" BO_ 100 0;\n"
      "BA_ \"CANFD_BRS\" BO_ 200 1;\n"
      "BA_ \"Env\" EV_ SomeVariable 3;\n"
      "BA_ \"NoDefinition\" BO_ 100 1;\n"    // 20
      "BA_ \"GenMsgSendType\" BO_ 999 0;\n"  // 21
      "BA_DEF_DEF_ \"Orphan\" 1;\n");        // 22
  CHECK(db.messages.size() == 3);
  REQUIRE(db.warnings.size() == 3);
  CHECK(db.warnings[0] ==
        "test.dbc:21: BA_ \"GenMsgSendType\" for message id 999, which no BO_ defines; ignored");
  CHECK(db.warnings[1] ==
        "test.dbc:22: BA_DEF_DEF_ for attribute 'Orphan', which no BA_DEF_ defines");
  CHECK(db.warnings[2] ==
        "test.dbc:20: BA_ for attribute 'NoDefinition', which no BA_DEF_ defines; read as written");
}

}  // namespace flipnet::tools::testing

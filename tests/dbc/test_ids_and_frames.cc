// Message ids and frames: bit 31 of the DBC id marks a 29-bit id (docs/dbc.md), numbers
// that cannot be CAN ids are flagged, CANdb++'s pseudo message is skipped, and frame lengths are
// checked against classic CAN and CAN FD (section 3).
#include <catch2/catch.hpp>

#include <string>

#include "tests/dbc/dbc_test_support.h"
#include "tools/dbc/dbc_reader.h"

namespace flipnet::tools::testing {

TEST_CASE("ids: bit 31 marks an extended id and is not part of it") {
  const DbcDatabase db = parse(
      "BO_ 2364540158 EEC1: 8 Engine\n"  // 0x8CF004FE: J1939 EEC1 0x0CF004FE
      " SG_ EngineSpeed : 24|16@1+ (0.125,0) [0|8031.875] \"rpm\" Vector__XXX\n"
      "BO_ 2047 Highest: 8 Vector__XXX\n"
      "BO_ 2147483648 ExtendedZero: 8 Engine\n"
      "BO_ 2684354559 ExtendedHighest: 8 Engine\n"    // 0x9FFFFFFF
      "BO_ 4160749567 ExtendedTooHigh: 8 Engine\n");  // 0xF7FFFFFF: bits 29 and 30 set too
  REQUIRE(db.messages.size() == 5);
  CHECK(db.messages[0].id == 0x0CF004FEu);
  CHECK(db.messages[0].extended);
  CHECK(!db.messages[0].pseudo_id);
  CHECK(db.messages[0].transmitter == "Engine");
  CHECK(db.messages[0].signals[0].receivers.empty());  // Vector__XXX is "no node"
  CHECK(db.messages[1].id == 0x7FFu);
  CHECK(!db.messages[1].extended);
  CHECK(db.messages[1].transmitter.empty());
  CHECK(db.messages[2].id == 0u);
  CHECK(db.messages[2].extended);
  CHECK(db.messages[3].id == 0x1FFFFFFFu);
  CHECK(!db.messages[3].pseudo_id);
  CHECK(db.messages[4].id == 0x77FFFFFFu);  // every bit but 31 kept
  CHECK(db.messages[4].extended);
  CHECK(db.messages[4].pseudo_id);
  CHECK(db.warnings.size() == 1);
}

TEST_CASE("ids: a number no CAN frame can carry is read, flagged and warned about") {
  const DbcDatabase db = parse(
      "BO_ 2048 JustAbove: 8 ECU\n"
      "BO_ 1075054137 SubFrame: 8 ECU\n");  // 0x40140639, as toyota_2017_ref_pt.dbc writes
  REQUIRE(db.messages.size() == 2);
  CHECK(db.messages[0].pseudo_id);
  CHECK(db.messages[1].id == 0x40140639u);
  CHECK(db.messages[1].pseudo_id);
  CHECK(!db.messages[1].extended);
  CHECK(has_warning(db,
                    "test.dbc:2: message 'SubFrame': id 1075054137 (0x40140639) is not a CAN "
                    "identifier (above 0x7FF without bit 31)"));
}

TEST_CASE("ids: the same number as standard and as extended id are two frames") {
  const DbcDatabase db = parse("BO_ 256 Std: 8 ECU\nBO_ 2147483904 Ext: 8 ECU\n");
  REQUIRE(db.messages.size() == 2);
  CHECK(db.messages[0].id == db.messages[1].id);
  CHECK(db.messages[0].extended != db.messages[1].extended);
}

TEST_CASE("ids: VECTOR__INDEPENDENT_SIG_MSG and everything about it are skipped quietly") {
  const DbcDatabase db = parse(
      "BO_ 3221225472 VECTOR__INDEPENDENT_SIG_MSG: 0 Vector__XXX\n"
      " SG_ Loose : 0|8@1+ (1,0) [0|0] \"\" Vector__XXX\n"
      "BO_ 100 Real: 8 ECU\n"
      " SG_ Loose : 0|8@1+ (1,0) [0|0] \"\" ECU\n"
      "CM_ SG_ 3221225472 Loose \"free signal\";\n"
      "BA_DEF_ SG_ \"GenSigStartValue\" INT 0 100;\n"
      "BA_ \"GenSigStartValue\" SG_ 3221225472 Loose 5;\n"
      "VAL_ 3221225472 Loose 0 \"zero\" ;\n");
  REQUIRE(db.messages.size() == 1);
  CHECK(db.messages[0].name == "Real");
  CHECK(db.messages[0].signals.size() == 1);
  CHECK(db.messages[0].signals[0].comment.empty());
  CHECK(db.warnings.empty());
}

TEST_CASE("frames: lengths beyond 8 bytes need CAN FD and FD has fixed lengths") {
  const std::string header =
      "BA_DEF_ BO_ \"VFrameFormat\" ENUM \"StandardCAN\",\"ExtendedCAN\",\"reserved\",\"J1939PG\","
      "\"reserved\",\"reserved\",\"reserved\",\"reserved\",\"reserved\",\"reserved\",\"reserved\","
      "\"reserved\",\"reserved\",\"reserved\",\"StandardCAN_FD\",\"ExtendedCAN_FD\";\n"
      "BA_DEF_DEF_ \"VFrameFormat\" \"StandardCAN\";\n";
  const DbcDatabase db = parse(
      "BO_ 1 Classic: 8 ECU\n"         // line 1
      "BO_ 2 TooLongForCan: 12 ECU\n"  // line 2: warning, not FD
      "BO_ 3 Fd: 12 ECU\n"             // line 3
      "BO_ 4 FdOddLength: 10 ECU\n"    // line 4: warning, padded to 12
      "BO_ 5 Empty: 0 ECU\n" +
      header +
      "BA_ \"VFrameFormat\" BO_ 3 14;\n"
      "BA_ \"VFrameFormat\" BO_ 4 14;\n");
  CHECK(!db.messages[0].fd);
  CHECK(db.messages[2].fd);
  CHECK(db.messages[3].fd);
  CHECK(db.messages[4].length == 0);
  REQUIRE(db.warnings.size() == 2);
  CHECK(db.warnings[0] ==
        "test.dbc:2: message 'TooLongForCan' has 12 bytes, more than classic CAN carries, but "
        "VFrameFormat does not make it CAN FD");
  CHECK(db.warnings[1] ==
        "test.dbc:4: message 'FdOddLength' has 10 bytes, not a CAN FD length: "
        "it is sent padded to the next one");
}

TEST_CASE("frames: every production file's messages are where the text puts them") {
  const DbcDatabase vw = read_dbc_file(production_dbc("vw_mqb.dbc"));
  size_t extended = 0;
  for (const DbcMessage& message : vw.messages) extended += message.extended ? 1 : 0;
  CHECK(extended == 12);  // KN_* and NMH_*: 0x17F000xx and 0x1B0000xx
  const DbcDatabase esr = read_dbc_file(production_dbc("ESR.dbc"));
  CHECK(esr.messages.front().line > 0);
  for (const DbcMessage& message : esr.messages) CHECK(!message.pseudo_id);
}

}  // namespace flipnet::tools::testing

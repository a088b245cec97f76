// What production files do that the grammar does not allow, read anyway with a warning; and the
// statements the reader parses only to skip.
#include <catch2/catch.hpp>

#include <string>

#include "tests/dbc/dbc_test_support.h"

namespace flipnet::tools::testing {

TEST_CASE("quirks: a missing semicolon before a keyword on a new line or at the end is a warning") {
  const DbcDatabase db = parse(
      "BO_ 100 Msg: 8 ECU\n"
      " SG_ A : 0|8@1+ (1,0) [0|0] \"\" ECU\n"
      " SG_ B : 8|8@1+ (1,0) [0|0] \"\" ECU\n"
      "VAL_ 100 A 0 \"off\" 1 \"on\"\n"  // line 4
      "VAL_ 100 B 0 \"low\"\n"
      "  1 \"high\"\n"  // entries may go on over lines: line 6
      "CM_ SG_ 100 A \"no semicolon\"\n"
      "CM_ SG_ 100 B \"last\"");  // line 8, at the end of the file
  CHECK(signal_of(db, "Msg.A").value_descriptions.size() == 2);
  CHECK(signal_of(db, "Msg.B").value_descriptions.at(1) == "high");
  CHECK(signal_of(db, "Msg.A").comment == "no semicolon");
  CHECK(signal_of(db, "Msg.B").comment == "last");
  REQUIRE(db.warnings.size() == 4);
  CHECK(db.warnings[0] == "test.dbc:4: missing ';' after VAL_ 100 A");
  CHECK(db.warnings[1] == "test.dbc:6: missing ';' after VAL_ 100 B");
  CHECK(db.warnings[2] == "test.dbc:7: missing ';' after the comment");
  CHECK(db.warnings[3] == "test.dbc:8: missing ';' after the comment");
}

TEST_CASE("quirks: entries for messages, signals and nodes that do not exist are warnings") {
  const DbcDatabase db = parse(
      "BU_: ECU\n"
      "BO_ 100 Msg: 8 ECU\n"
      " SG_ A : 0|8@1+ (1,0) [0|0] \"\" ECU\n"
      "CM_ SG_ 100 Gone \"removed long ago\";\n"
      "CM_ BO_ 555 \"no such message\";\n"
      "CM_ BU_ Nobody \"no such node\";\n"
      "VAL_ 100 Gone 0 \"x\" ;\n"
      "SIG_VALTYPE_ 100 Gone : 1;\n"
      "SG_MUL_VAL_ 100 Gone A 0-0;\n");
  REQUIRE(db.warnings.size() == 6);
  CHECK(db.warnings[0] ==
        "test.dbc:4: CM_ for signal 'Gone', which message 'Msg' does not have; ignored");
  CHECK(db.warnings[1] == "test.dbc:5: CM_ for message id 555, which no BO_ defines; ignored");
  CHECK(db.warnings[2] == "test.dbc:6: CM_ for node 'Nobody', which BU_ does not list; ignored");
  CHECK(db.warnings[3] ==
        "test.dbc:7: VAL_ for signal 'Gone', which message 'Msg' does not have; ignored");
}

TEST_CASE("quirks: every statement outside the subset is parsed to its end and dropped") {
  const DbcDatabase db = parse(
      "VERSION \"HIPBNYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYYY/4/%%%/4/'%**4YYY///\"\n"
      "NS_ :\n\tNS_DESC_\n\tCM_\n\tBA_DEF_\n\tBA_\n\tVAL_\n\tBU_SG_REL_\n\tSG_MUL_VAL_\n"
      "BS_: 500 : 12,34\n"
      "BU_: ECU Gateway\n"
      "VAL_TABLE_ OnOff 1 \"On\" 0 \"Off\" ;\n"
      "BO_ 100 Msg: 8 ECU\n"
      " SG_ A : 0|8@1+ (1,0) [0|0] \"\" Gateway\n"
      "BO_TX_BU_ 100 : ECU,Gateway;\n"
      "EV_ EnvSpeed: 0 [0|250] \"km/h\" 0 1 DUMMY_NODE_VECTOR0 Vector__XXX;\n"
      "ENVVAR_DATA_ EnvData: 4;\n"
      "VAL_ EnvSpeed 0 \"stop\" ;\n"
      "SGTYPE_ SigType : 8@1+ (1,0) [0|0] \"\" 0 OnOff;\n"
      "SIG_GROUP_ 100 Group 1 : A;\n"
      "SIGTYPE_VALTYPE_ SigType : 0;\n"
      "CM_ EV_ EnvSpeed \"speed\";\n"
      "CM_ BU_ ECU \"the engine\";\n"
      "CM_ \"whole database\";\n"
      "BA_DEF_REL_ BU_SG_REL_ \"GenSigTimeoutTime\" INT 0 65535;\n"
      "BA_DEF_DEF_REL_ \"GenSigTimeoutTime\" 0;\n"
      "BA_REL_ \"GenSigTimeoutTime\" BU_SG_REL_ Gateway SG_ 100 A 100;\n"
      "BU_SG_REL_ Gateway SG_ 100 A;\n"
      "CAT_DEF_ 1 Cat 0;\n"
      "FILTER 0 ;\n");
  CHECK(db.warnings.empty());
  CHECK(db.version.substr(0, 6) == "HIPBNY");
  CHECK(db.comment == "whole database");
  REQUIRE(db.nodes.size() == 2);
  CHECK(db.nodes[0].comment == "the engine");
  REQUIRE(db.value_tables.size() == 1);
  CHECK(db.value_tables[0].entries.at(1) == "On");
  CHECK(db.messages.size() == 1);
}

TEST_CASE("quirks: an empty file is an empty database") {
  const DbcDatabase db = parse("");
  CHECK(db.messages.empty());
  CHECK(db.warnings.empty());
}

}  // namespace flipnet::tools::testing

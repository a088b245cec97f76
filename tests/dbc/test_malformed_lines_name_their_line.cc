// A wrong line stops the reader with "FILE:LINE: what is wrong (near 'token')": one case per
// kind of mistake, each checked for the whole message, line number included.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "tests/dbc/dbc_test_support.h"

namespace flipnet::tools::testing {
namespace {

// Lines 1-4; a case's text starts at line 5.
const std::string kHeader = "VERSION \"\"\nNS_ :\nBS_:\nBU_: ECU\n";
const std::string kMessage = "BO_ 100 Msg: 8 ECU\n SG_ Sig : 0|8@1+ (1,0) [0|255] \"\" ECU\n";

struct Case {
  const char* what;
  std::string body;      // after kHeader
  std::string expected;  // the whole message
};

}  // namespace

TEST_CASE("malformed: each mistake is an error naming its line and the token") {
  const std::vector<Case> cases = {
      {"id not a number", "BO_ x100 Msg: 8 ECU\n",
       "test.dbc:5: expected the message id (an unsigned integer) (near 'x100')"},
      {"no ':' after the message name", "BO_ 100 Msg 8 ECU\n",
       "test.dbc:5: expected ':' after the message name (near '8')"},
      {"message longer than CAN FD's 64 bytes", "BO_ 100 Msg: 65 ECU\n",
       "test.dbc:5: the message length in bytes is above 64 (near '65')"},
      {"no transmitter", "BO_ 100 Msg: 8\n SG_ Sig : 0|8@1+ (1,0) [0|255] \"\" ECU\n",
       "test.dbc:6: expected the transmitting node (letters, digits, '_') (near 'SG_')"},
      {"end of file inside a statement", "BO_ 100 Msg:",
       "test.dbc:5: expected the message length in bytes (an unsigned integer) (near 'end of "
       "file')"},
      {"no '|' in the layout", "BO_ 100 Msg: 8 ECU\n SG_ Sig : 0 8@1+ (1,0) [0|255] \"\" ECU\n",
       "test.dbc:6: expected '|' between the start bit and the length (near '8')"},
      {"byte order 2", "BO_ 100 Msg: 8 ECU\n SG_ Sig : 0|8@2+ (1,0) [0|255] \"\" ECU\n",
       "test.dbc:6: expected the byte order and sign after '@': 1+, 1-, 0+ or 0- (near '2+')"},
      {"no sign", "BO_ 100 Msg: 8 ECU\n SG_ Sig : 0|8@1 (1,0) [0|255] \"\" ECU\n",
       "test.dbc:6: expected the byte order and sign after '@': 1+, 1-, 0+ or 0- (near '1')"},
      {"factor not a number", "BO_ 100 Msg: 8 ECU\n SG_ Sig : 0|8@1+ (x,0) [0|255] \"\" ECU\n",
       "test.dbc:6: expected the factor (a number) (near 'x')"},
      {"no ')'", "BO_ 100 Msg: 8 ECU\n SG_ Sig : 0|8@1+ (1,0 [0|255] \"\" ECU\n",
       "test.dbc:6: expected ')' after the offset (near '[')"},
      {"unit without quotes", "BO_ 100 Msg: 8 ECU\n SG_ Sig : 0|8@1+ (1,0) [0|255] km ECU\n",
       "test.dbc:6: expected the unit in double quotes (near 'km')"},
      {"length 0", "BO_ 100 Msg: 8 ECU\n SG_ Sig : 0|0@1+ (1,0) [0|255] \"\" ECU\n",
       "test.dbc:6: signal 'Sig' is 0 bits long; a signal has 1 to 64 bits (near '0')"},
      {"length 65", "BO_ 100 Msg: 64 ECU\n SG_ Sig : 0|65@1+ (1,0) [0|255] \"\" ECU\n",
       "test.dbc:6: signal 'Sig' is 65 bits long; a signal has 1 to 64 bits (near '65')"},
      {"bad multiplexer indicator", "BO_ 100 Msg: 8 ECU\n SG_ Sig x1 : 0|8@1+ (1,0) [0|1] \"\" E\n",
       "test.dbc:6: expected ':' or the multiplexer indicator M, mN or mNM (near 'x1')"},
      {"IEEE float that is not 32 bits", kMessage + "SIG_VALTYPE_ 100 Sig : 1;\n",
       "test.dbc:7: signal 'Sig' is 8 bits long (line 6), but an IEEE float has 32 (near '1')"},
      {"IEEE double that is not 64 bits",
       "BO_ 100 Msg: 8 ECU\n SG_ Sig : 0|32@1- (1,0) [0|0] \"\" ECU\nSIG_VALTYPE_ 100 Sig : 2;\n",
       "test.dbc:7: signal 'Sig' is 32 bits long (line 6), but an IEEE double has 64 (near '2')"},
      {"value type 3", kMessage + "SIG_VALTYPE_ 100 Sig : 3;\n",
       "test.dbc:7: the value type (0 integer, 1 IEEE float, 2 IEEE double) is above 2 (near '3')"},
      {"message id used twice", kMessage + "BO_ 100 Other: 8 ECU\n",
       "test.dbc:7: message id 100 is already used by 'Msg' at line 5 (near '100')"},
      {"message name used twice", kMessage + "BO_ 101 Msg: 8 ECU\n",
       "test.dbc:7: message name 'Msg' is already used at line 5 (near 'BO_')"},
      {"signal name used twice in a message",
       kMessage + " SG_ Sig : 8|8@1+ (1,0) [0|255] \"\" ECU\n",
       "test.dbc:7: signal 'Sig' is already in message 'Msg' (line 6) (near 'Sig')"},
      {"unknown keyword", kMessage + "B0_ 200 X: 8 ECU\n",
       "test.dbc:7: unknown DBC keyword (near 'B0_')"},
      {"statement not starting with a keyword", kMessage + "\"text\";\n",
       "test.dbc:7: expected a DBC keyword to start a statement (near '\"text\"')"},
      {"SG_ away from its BO_",
       kMessage + "CM_ \"x\";\n SG_ Late : 8|8@1+ (1,0) [0|255] \"\" ECU\n",
       "test.dbc:8: SG_ outside a message: signals follow their BO_ line (near 'SG_')"},
      {"character no token has", "BO_ 100 Msg: 8 ECU #\n",
       "test.dbc:5: unexpected character outside a string (near '#\\x0a')"},
      {"string never closed", kMessage + "CM_ SG_ 100 Sig \"no end;\n\n",
       "test.dbc:7: string is not closed by '\"' before the end of the file (near '\"no end;\\x0a"
       "\\x0a')"},
      {"value that is not an integer", kMessage + "VAL_ 100 Sig 1.5 \"half\" ;\n",
       "test.dbc:7: expected a value (an integer) (near '1.5')"},
      {"value without its text", kMessage + "VAL_ 100 Sig 1 \"one\" 2 ;\n",
       "test.dbc:7: expected the description of value 2 in double quotes (near ';')"},
      {"second string where ';' belongs", kMessage + "CM_ \"a\" \"b\";\n",
       "test.dbc:7: expected ';' after the comment (near '\"b\"')"},
      {"keyword on the same line where ';' belongs", kMessage + "CM_ \"a\" VAL_ 100 Sig 1 \"x\";\n",
       "test.dbc:7: expected ';' after the comment (near 'VAL_')"},
      {"comment on an unknown object", kMessage + "CM_ XX_ 100 \"a\";\n",
       "test.dbc:7: expected the comment in double quotes or BU_, BO_, SG_ or EV_ after CM_ "
       "(near 'XX_')"},
      {"unknown attribute type", kMessage + "BA_DEF_ BO_ \"X\" INTEGER 0 10;\n",
       "test.dbc:7: unknown attribute type; expected INT, HEX, FLOAT, STRING or ENUM (near "
       "'INTEGER')"},
      {"mux range backwards", kMessage + "SG_MUL_VAL_ 100 Sig Sw 5-3;\n",
       "test.dbc:7: value range ends below its start (near '5-3')"},
      {"mux range not a range", kMessage + "SG_MUL_VAL_ 100 Sig Sw 5;\n",
       "test.dbc:7: expected a value range such as 3-5 (near '5')"},
      {"negative cycle time",
       kMessage +
           "BA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 1000;\nBA_ \"GenMsgCycleTime\" BO_ 100 -5;\n",
       "test.dbc:8: GenMsgCycleTime must be a whole number of milliseconds, 0 or more (near '-5')"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    CHECK(parse_error(kHeader + c.body) == c.expected);
  }
}

TEST_CASE("malformed: line numbers count the lines inside multi-line strings") {
  const std::string text = kHeader + kMessage +
                           "CM_ SG_ 100 Sig \"first\nsecond\nthird\";\n"  // lines 7-9
                           "BO_ 100 Again: 8 ECU\n";                      // line 10
  CHECK(parse_error(text) ==
        "test.dbc:10: message id 100 is already used by 'Msg' at line 5 (near '100')");
}

TEST_CASE("malformed: the near text is cut and made printable") {
  const std::string long_word(300, 'x');
  const std::string message = parse_error("BO_ " + long_word + " Msg: 8 ECU\n");
  CHECK(message.size() < 160);
  CHECK(message.find("(near 'xxxx") != std::string::npos);
  CHECK(message.find("...')") != std::string::npos);
  // A control byte in the source never reaches the terminal as it is.
  CHECK(parse_error("BO_ 100 Msg: 8 ECU \x1b[31m\n").find("\\x1b") != std::string::npos);
}

}  // namespace flipnet::tools::testing

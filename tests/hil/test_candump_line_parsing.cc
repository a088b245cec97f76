// The HIL tests read candump -L and python_can_peer.py through this parser; it must get every
// field right, or a HIL check could pass or fail for the parser's sake.
#include <catch2/catch.hpp>

#include "tests/hil/candump_line.h"

using flipnet::linux_port::testing::LoggedFrame;
using flipnet::linux_port::testing::parse_candump_line;
using flipnet::linux_port::testing::parse_candump_output;

TEST_CASE("candump -L lines give id, width, FD flags, remote, error and bytes") {
  LoggedFrame f;
  REQUIRE(parse_candump_line("(1797137932.947776) vcan0 123#DEADBEEF", &f));
  CHECK(f.interface == "vcan0");
  CHECK(f.id == 0x123);
  CHECK_FALSE(f.extended);
  CHECK_FALSE(f.fd);
  CHECK(f.data == std::vector<uint8_t>{0xDE, 0xAD, 0xBE, 0xEF});
  REQUIRE(parse_candump_line("(1.0) vcan0 00000123#", &f));
  CHECK(f.extended);
  CHECK(f.id == 0x123);
  CHECK(f.data.empty());
  REQUIRE(parse_candump_line("(1.0) vcan0 7FF##10102", &f));
  CHECK(f.fd);
  CHECK(f.fd_flags == 1);
  CHECK(f.data == std::vector<uint8_t>{1, 2});
  REQUIRE(parse_candump_line("(1.0) vcan0 123#R", &f));
  CHECK(f.remote);
  REQUIRE(parse_candump_line("(1.0) vcan0 20000040#0000000000000000", &f));
  CHECK(f.error);
  CHECK(f.id == 0x40);
}

TEST_CASE("lines that are not frames are skipped, malformed ones refused") {
  LoggedFrame f;
  CHECK_FALSE(parse_candump_line("ready", &f));
  CHECK_FALSE(parse_candump_line("(1.0) vcan0 1234#00", &f));  // 4 digits: neither width
  CHECK_FALSE(parse_candump_line("(1.0) vcan0 123#0", &f));    // half a byte
  CHECK(parse_candump_output("ready\n(1.0) vcan0 123#01\ndone\n(2.0) vcan0 124#02\n").size() == 2);
}

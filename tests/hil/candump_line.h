// One line of `candump -L` (the log format), which python_can_peer.py prints too:
// "(1700000000.123456) vcan0 123#DEADBEEF", "1ABCDE0F#..", "123##1AABB" (FD, flags nibble),
// "123#R" (remote). The parse is strict, so a wrong id width or flag shows as a mismatch.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flipnet::linux_port::testing {

struct LoggedFrame {
  std::string interface;
  uint32_t id = 0;  // the id alone; for error frames the class bits (CAN_ERR_FLAG stripped)
  bool extended = false;
  bool fd = false;
  uint8_t fd_flags = 0;  // the nibble after "##": CANFD_BRS 1, CANFD_ESI 2 (FDF 4 on 6.2+)
  bool remote = false;
  bool error = false;
  std::vector<uint8_t> data;
};

// False for a line that is not a frame (e.g. "ready").
bool parse_candump_line(const std::string& line, LoggedFrame* frame);

// Every frame line of a whole output, in order.
std::vector<LoggedFrame> parse_candump_output(const std::string& text);

}  // namespace flipnet::linux_port::testing

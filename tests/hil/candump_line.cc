#include "tests/hil/candump_line.h"

#include <cstdlib>
#include <sstream>

namespace flipnet::linux_port::testing {

namespace {

bool parse_hex_bytes(const std::string& text, std::vector<uint8_t>* bytes) {
  if (text.size() % 2 != 0) return false;
  for (size_t i = 0; i < text.size(); i += 2) {
    char* end = nullptr;
    const std::string pair = text.substr(i, 2);
    const unsigned long value = std::strtoul(pair.c_str(), &end, 16);
    if (end != pair.c_str() + 2) return false;
    bytes->push_back(static_cast<uint8_t>(value));
  }
  return true;
}

}  // namespace

bool parse_candump_line(const std::string& line, LoggedFrame* frame) {
  std::istringstream fields(line);
  std::string stamp, interface, body;
  if (!(fields >> stamp >> interface >> body) || stamp.front() != '(') return false;
  const size_t hash = body.find('#');
  if (hash != 3 && hash != 8) return false;
  *frame = LoggedFrame{};
  frame->interface = interface;
  char* end = nullptr;
  const std::string id_text = body.substr(0, hash);
  const unsigned long id = std::strtoul(id_text.c_str(), &end, 16);
  if (end != id_text.c_str() + hash) return false;
  frame->extended = hash == 8;
  frame->id = static_cast<uint32_t>(id);
  if (frame->extended && (frame->id & 0x20000000u)) {
    frame->error = true;
    frame->extended = false;
    frame->id &= 0x1FFFFFFFu;
  }
  std::string rest = body.substr(hash + 1);
  if (rest == "R" || (rest.size() == 2 && rest[0] == 'R')) {
    frame->remote = true;
    return true;
  }
  if (!rest.empty() && rest[0] == '#') {
    if (rest.size() < 2) return false;
    frame->fd = true;
    frame->fd_flags = static_cast<uint8_t>(std::strtoul(rest.substr(1, 1).c_str(), nullptr, 16));
    rest = rest.substr(2);
  }
  return parse_hex_bytes(rest, &frame->data);
}

std::vector<LoggedFrame> parse_candump_output(const std::string& text) {
  std::vector<LoggedFrame> frames;
  std::istringstream lines(text);
  std::string line;
  LoggedFrame frame;
  while (std::getline(lines, line)) {
    if (parse_candump_line(line, &frame)) frames.push_back(frame);
  }
  return frames;
}

}  // namespace flipnet::linux_port::testing

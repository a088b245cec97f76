#include "tools/can_binding/can_binding_flags.h"

#include <cerrno>
#include <cstdlib>

#include "tools/common/tool_error.h"

namespace flipnet::tools {
namespace {

// "MESSAGE:REST" split at the first ':' (a DBC name never holds one); both halves non-empty.
void split_item(const std::string& value, const std::string& flag, const char* shape,
                std::string* message, std::string* rest) {
  const size_t colon = value.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 >= value.size())
    throw ToolError(flag + ": '" + value + "' is not " + shape);
  *message = value.substr(0, colon);
  *rest = value.substr(colon + 1);
}

uint64_t parse_unsigned(const std::string& text, uint64_t max, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const bool hex = text.size() > 2 && (text[1] == 'x' || text[1] == 'X') && text[0] == '0';
  const unsigned long long n = std::strtoull(text.c_str(), &end, hex ? 16 : 10);
  if (text.empty() || text[0] == '-' || text[0] == '+' || *end != '\0' || errno == ERANGE ||
      n > max)
    throw ToolError(what + ": '" + text + "' is not a whole number from 0 to " +
                    std::to_string(max));
  return n;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ",") + item;
  return out;
}

}  // namespace

std::vector<std::string> parse_signal_list(const std::string& value, const std::string& flag) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = value.find(',', start);
    const std::string item =
        value.substr(start, comma == std::string::npos ? comma : comma - start);
    if (item.empty())
      throw ToolError(flag + ": empty signal name (item " + std::to_string(out.size() + 1) +
                      " of '" + value + "')");
    out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

E2eFlag parse_e2e_flag(const std::string& value) {
  E2eFlag f;
  std::string rest;
  split_item(value, "--e2e", "MESSAGE:DATA_ID or MESSAGE:DATA_ID:MAX_DELTA_COUNTER", &f.message,
             &rest);
  const size_t colon = rest.find(':');
  f.data_id = static_cast<uint16_t>(
      parse_unsigned(rest.substr(0, colon), 0xFFFF, "--e2e " + f.message + " DataID"));
  if (colon != std::string::npos) {
    const uint64_t delta =
        parse_unsigned(rest.substr(colon + 1), 255, "--e2e " + f.message + " max delta counter");
    if (delta == 0) throw ToolError("--e2e " + f.message + ": the max delta counter must be 1-255");
    f.max_delta_counter = static_cast<uint8_t>(delta);
  }
  return f;
}

RxTimeoutFlag parse_rx_timeout_flag(const std::string& value) {
  RxTimeoutFlag f;
  std::string ms = value;
  if (value.find(':') != std::string::npos) {
    split_item(value, "--rx-timeout-ms", "MESSAGE:MS", &f.message, &ms);
  } else if (value.empty() || value.find_first_not_of("0123456789") != std::string::npos) {
    throw ToolError("--rx-timeout-ms: '" + value +
                    "' is neither MS (the default for every received message without a cycle "
                    "time) nor MESSAGE:MS");
  }
  const std::string what = "--rx-timeout-ms " + (f.message.empty() ? value : f.message);
  f.timeout_ms = static_cast<uint32_t>(parse_unsigned(ms, 0xFFFFFFFFu, what));
  if (f.timeout_ms == 0) throw ToolError(what + ": must be at least 1 ms");
  return f;
}

void check_can_flag_combinations(const CanBindingFlags& f) {
  if (f.dbc.empty()) {
    const char* flag = !f.obs.empty()   ? "--obs"
                       : !f.act.empty() ? "--act"
                       : !f.e2e.empty() ? "--e2e"
                                        : "--rx-timeout-ms";
    if (f.any()) throw ToolError(std::string(flag) + " binds CAN signals: it needs --dbc FILE");
    return;
  }
  if (f.obs.empty() || f.act.empty())
    throw ToolError(std::string("--dbc needs both --obs and --act: every model input and output ") +
                    "must be bound to a signal (" + (f.obs.empty() ? "--obs" : "--act") +
                    " is missing)");
}

std::string describe_can_flags(const CanBindingFlags& f) {
  if (f.dbc.empty()) return "";
  std::string out = " --dbc " + f.dbc + " --obs " + joined(f.obs) + " --act " + joined(f.act);
  for (const std::string& e : f.e2e) out += " --e2e " + e;
  for (const std::string& t : f.rx_timeout) out += " --rx-timeout-ms " + t;
  return out;
}

}  // namespace flipnet::tools

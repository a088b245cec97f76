#include "tests/dbc/dbc_test_support.h"

#include <catch2/catch.hpp>

#include "tools/common/tool_error.h"
#include "tools/dbc/dbc_reader.h"

namespace flipnet::tools::testing {

std::string production_dbc(const std::string& name) {
  return std::string(FLIPNET_THIRD_PARTY_FIXTURES) + "/dbc/" + name;
}

std::string reference_json(const std::string& name) {
  return std::string(FLIPNET_SOURCE_DIR) + "/tests/dbc/fixtures/" + name;
}

DbcDatabase parse(const std::string& text) {
  return parse_dbc(text, kTestFile);
}

std::string parse_error(const std::string& text) {
  try {
    parse_dbc(text, kTestFile);
  } catch (const ToolError& e) {
    return e.what();
  }
  FAIL("no error for:\n" << text);
  return "";
}

const DbcSignal& signal_of(const DbcDatabase& db, const std::string& message_dot_signal) {
  const size_t dot = message_dot_signal.find('.');
  for (const DbcMessage& message : db.messages) {
    if (message.name != message_dot_signal.substr(0, dot)) continue;
    for (const DbcSignal& signal : message.signals)
      if (signal.name == message_dot_signal.substr(dot + 1)) return signal;
  }
  FAIL("no signal " << message_dot_signal);
  throw std::logic_error("unreachable");
}

bool has_warning(const DbcDatabase& db, const std::string& part) {
  for (const std::string& warning : db.warnings)
    if (warning.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace flipnet::tools::testing

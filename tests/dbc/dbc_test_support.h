// Helpers of the DBC reader tests: fixture paths, parsing a DBC text written in the test, and
// catching the error a malformed one must raise.
#pragma once

#include <string>

#include "tools/dbc/dbc_model.h"

namespace flipnet::tools::testing {

// The DBC files in tests read are named "test.dbc" in messages.
inline constexpr const char* kTestFile = "test.dbc";

std::string production_dbc(const std::string& name);  // tests/fixtures/third_party/dbc/<name>
std::string reference_json(const std::string& name);  // tests/dbc/fixtures/<name>

DbcDatabase parse(const std::string& text);

// The message of the ToolError that parsing `text` throws; fails the test if none is thrown.
std::string parse_error(const std::string& text);

// The signal "MESSAGE.SIGNAL" of `db`; fails the test if there is none.
const DbcSignal& signal_of(const DbcDatabase& db, const std::string& message_dot_signal);

// True if some warning contains `part`.
bool has_warning(const DbcDatabase& db, const std::string& part);

}  // namespace flipnet::tools::testing

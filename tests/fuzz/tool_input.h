// The contract of the host tools' readers under fuzzing: a bad input is a ToolError with a
// message; any other exception escaping (std::out_of_range, a JSON library's own, bad_alloc from
// a size taken on trust) is a finding, and so is an empty message.
#pragma once

#include "tests/fuzz/fuzz_input.h"
#include "tools/common/tool_error.h"

namespace flipnet::testing {

template <typename Read>
void expect_tool_error_or_success(Read read) {
  try {
    read();
  } catch (const tools::ToolError& e) {
    FLIPNET_FUZZ_REQUIRE(e.what()[0] != '\0');
  }
}

}  // namespace flipnet::testing

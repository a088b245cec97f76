// --c-array: the header holds exactly the blob's bytes, aligned, with its size and a guard.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <sstream>

#include "tools/common/tool_error.h"
#include "tools/export/c_array.h"

namespace flipnet::tools {
namespace {

using Catch::Matchers::Contains;

TEST_CASE("the array lists every byte in order, with its size, guard and source comment") {
  std::vector<uint8_t> blob(40);
  for (size_t i = 0; i < blob.size(); ++i) blob[i] = static_cast<uint8_t>(i * 7);
  blob[32] = 0x78, blob[33] = 0x56, blob[34] = 0x34, blob[35] = 0x12;  // "CRC" field
  const std::string h = make_c_array_header(blob, "pendulum_policy", "runs/pendulum");
  CHECK_THAT(h, Contains("#ifndef FLIPNET_BLOB_PENDULUM_POLICY_H_"));
  CHECK_THAT(h, Contains("alignas(16) static const unsigned char pendulum_policy[] = {"));
  CHECK_THAT(h, Contains("static const unsigned int pendulum_policy_size = 40u;"));
  CHECK_THAT(h, Contains("// Source: runs/pendulum"));
  CHECK_THAT(h, Contains("CRC-32 0x12345678"));
  // Parse the bytes back.
  const size_t open = h.find("= {") + 3, close = h.find("};");
  std::istringstream in(h.substr(open, close - open));
  std::vector<uint8_t> parsed;
  for (std::string item; std::getline(in, item, ',');) {
    if (item.find("0x") != std::string::npos)
      parsed.push_back(static_cast<uint8_t>(std::strtoul(item.c_str(), nullptr, 16)));
  }
  CHECK(parsed == blob);
}

TEST_CASE("names that are not C identifiers are refused") {
  for (const char* bad : {"", "1abc", "a-b", "a b", "__x", "_Upper", "x.y"})
    CHECK_THROWS_AS(check_c_identifier(bad), ToolError);
  CHECK_NOTHROW(check_c_identifier("_lower"));
  CHECK_NOTHROW(check_c_identifier("model_v2"));
}

}  // namespace
}  // namespace flipnet::tools

// SHA-256 of the checkpoint bytes, recorded in the blob so an export can be traced to its file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flipnet::tools {

// Lower-case hex digest (64 characters), computed with OpenSSL's EVP interface.
std::string sha256_hex(const std::vector<uint8_t>& bytes);

}  // namespace flipnet::tools

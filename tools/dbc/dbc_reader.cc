#include "tools/dbc/dbc_reader.h"

#include <vector>

#include "tools/common/file_bytes.h"
#include "tools/dbc/dbc_parser.h"

namespace flipnet::tools {

DbcDatabase read_dbc_file(const std::string& path) {
  const std::vector<uint8_t> bytes = read_file_bytes(path, kMaxDbcBytes);
  return parse_dbc(std::string(bytes.begin(), bytes.end()), path);
}

}  // namespace flipnet::tools

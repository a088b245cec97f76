// Host tools (exporter, replay, simulator) report a bad input by throwing ToolError with a message
// that names the file and the place; main() prints it and exits non-zero. The runtime never throws:
// it returns flipnet::Status instead.
#pragma once

#include <stdexcept>
#include <string>

namespace flipnet::tools {

class ToolError : public std::runtime_error {
 public:
  explicit ToolError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace flipnet::tools

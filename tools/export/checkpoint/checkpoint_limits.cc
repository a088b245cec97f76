#include "tools/export/checkpoint/checkpoint_limits.h"

#include "tools/common/printable_text.h"
#include "tools/common/tool_error.h"

namespace flipnet::tools {

void check_tensor_count(size_t count, const std::string& where) {
  if (count > kMaxCheckpointTensors) {
    throw ToolError(where + ": state dict of " + std::to_string(count) +
                    " tensors is too many; the limit is " + std::to_string(kMaxCheckpointTensors));
  }
}

void check_tensor_name(const std::string& name, const std::string& where) {
  if (name.size() > kMaxTensorNameBytes) {
    throw ToolError(where + ": tensor name '" + printable(name.substr(0, 40)) + "...' of " +
                    std::to_string(name.size()) + " bytes is too long; the limit is " +
                    std::to_string(kMaxTensorNameBytes));
  }
}

void ElementBudget::add(int64_t elements) {
  total_ += elements;  // each under 2^26 and the total checked every time: cannot overflow
  if (total_ > kMaxCheckpointElements) {
    throw ToolError(where_ + ": the tensors hold more than " +
                    std::to_string(kMaxCheckpointElements) + " elements together (" +
                    std::to_string(total_) + " so far); the limit is " +
                    std::to_string(kMaxCheckpointElements));
  }
}

}  // namespace flipnet::tools
